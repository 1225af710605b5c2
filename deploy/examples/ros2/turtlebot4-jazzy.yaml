# A TurtleBot 4 on ROS 2 Jazzy: its base takes geometry_msgs/TwistStamped on
# cmd_vel, and its RPLIDAR A1 scans 360 degrees. Copy to
# /etc/lost/agents/NAME.yaml, set the name and namespace, then
#   systemctl enable --now lost-agent@NAME
# Every key, with its default, is in docs/ros2.md and docs/agent.md.
name: tanis
team: lost
domain: 0
state_dir: /var/lib/lost
task: [source, home]
start_event: home            # switched on at home; "" if it starts anywhere
driver:
  kind: ros2
  ros_domain: 0              # the robot's ROS_DOMAIN_ID
  namespace: /tanis          # TurtleBot 4's namespace, if it was given one; "" for none
  cmd_vel: cmd_vel
  stamped: true              # Jazzy: TwistStamped
  odom: odom
  scan: scan
  events: lost/event
  use_sim_time: false
  stale_after_s: 0.5
  max_speed_m_s: 0.3         # TurtleBot 4: 0.31 m/s
  max_turn_rad_s: 1.9
lost: {crumb_period_s: 4, decay_s: 720, read_radius_m: 1.5, policy: optimistic}
controller: {body_radius: 0.18}   # a 0.34 m base
dds:
  profiles: /usr/share/lost/dds/profiles.xml
  participant_profile: lost_participant
  ros2_participant_profile: ros2_participant
log: {level: info}
