# An agent config for a robot under systemd: copy it to
# /etc/lost/agents/NAME.yaml, set the name, then
#   systemctl enable --now lost-agent@NAME
# Every key, with its default, is in docs/agent.md (/usr/share/doc/lost/agent.md).
name: bug
team: lost
domain: 0
state_dir: /var/lib/lost
driver:
  kind: sim
  scenario: /usr/share/lost/scenarios/office.yaml
  time_scale: 1.0
lost: {crumb_period_s: 4, decay_s: 720, read_radius_m: 1.5, policy: optimistic}
dds:
  profiles: /usr/share/lost/dds/profiles.xml
  participant_profile: lost_participant
  # discovery_server: 192.168.1.10:11811   # networks without multicast
  # interfaces: [wlan0]                      # the team on Wi-Fi only (names or IPv4 addresses)
log: {level: info}
