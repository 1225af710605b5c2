# A Gazebo diff-drive robot through ros_gz_bridge (gz-sim's DiffDrive and
# gpu_lidar bridged to /model/NAME/cmd_vel, odometry and scan), on sim time:
# the clock is /clock, which the bridge publishes. Every key is in docs/ros2.md and docs/agent.md.
name: fly
team: lost-gazebo
domain: 0
task: [source, home]
start_event: home
driver:
  kind: ros2
  ros_domain: 0
  namespace: /model/fly      # as ros_gz_bridge names a model's topics
  cmd_vel: cmd_vel
  stamped: false
  odom: odometry             # gz-sim's DiffDrive publishes .../odometry
  scan: scan
  events: lost/event
  use_sim_time: true
  stale_after_s: 0.5
  max_speed_m_s: 0.5
  max_turn_rad_s: 1.5
lost: {crumb_period_s: 4, decay_s: 720, read_radius_m: 1.5, policy: optimistic}
dds:
  profiles: /usr/share/lost/dds/profiles.xml
  participant_profile: lost_participant_local    # a simulation on this host
  ros2_participant_profile: ros2_participant_local
log: {level: info}
