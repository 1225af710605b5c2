# libFuzzer targets (the fuzz preset: clang, ASan and UBSan on everything).
# Each reads one kind of hostile input; test/fuzz/run.sh replays its corpus
# and its regressions, then fuzzes it for a while.
add_custom_target(lost_fuzz)
function(lost_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} lost::warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(lost_fuzz ${name})
endfunction()

lost_fuzz_target(fuzz_trail_msg lost::dds lost::core)       # 1. a lost/trail sample into an Agent
lost_fuzz_target(fuzz_team_msgs lost::dds lost::monitor)    # 2. TripEvent, AgentStatus, TaskEvent samples
lost_fuzz_target(fuzz_pgm lost::sim_world)                  # 3. a map's image
lost_fuzz_target(fuzz_map_yaml lost::sim_world)             #    a map_server YAML
lost_fuzz_target(fuzz_scenario_yaml lost::sim_world)        #    a scenario
lost_fuzz_target(fuzz_agent_config lost::agent_node)        #    an agent config
lost_fuzz_target(fuzz_logs lost::monitor)                   # 4. trips.csv and status.csv, reloaded

# The wire targets' seeds, from real samples (run by hand when the IDL changes).
add_executable(make_wire_seeds make_wire_seeds.cpp)
target_link_libraries(make_wire_seeds PRIVATE lost::dds lost::warnings)
lost_fuzz_target(fuzz_ros2_msgs lost::ros2_driver)          # 5. the ROS 2 driver's Odometry and LaserScan samples

# The ROS 2 target's seeds: an Odometry and three lasers' scans.
add_executable(make_ros2_seeds make_ros2_seeds.cpp)
target_link_libraries(make_ros2_seeds PRIVATE lost::ros2_driver lost::warnings)
