# A TurtleBot 3 (Burger) on ROS 2 Humble: geometry_msgs/Twist on cmd_vel, and
# an LDS-01 laser: 360 beams from 0 degrees, 0 where it measured nothing.
# No namespace by default. Every key, with its default, is in docs/ros2.md and docs/agent.md.
name: bug
team: lost
domain: 0
state_dir: /var/lib/lost
task: [source, home]
start_event: home
driver:
  kind: ros2
  ros_domain: 30             # TurtleBot 3's manuals use ROS_DOMAIN_ID=30
  namespace: ""
  cmd_vel: cmd_vel
  stamped: false             # Humble: Twist
  odom: odom
  scan: scan
  events: lost/event
  use_sim_time: false
  stale_after_s: 0.5
  max_speed_m_s: 0.22        # Burger: 0.22 m/s, 2.84 rad/s
  max_turn_rad_s: 2.84
lost: {crumb_period_s: 4, decay_s: 720, read_radius_m: 1.5, policy: optimistic}
controller: {body_radius: 0.11}   # a 0.18 m base
dds:
  profiles: /usr/share/lost/dds/profiles.xml
  participant_profile: lost_participant
  ros2_participant_profile: ros2_participant
log: {level: info}
