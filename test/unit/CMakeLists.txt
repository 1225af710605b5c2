lost_unit_test(test_core
  core/test_transform.cpp
  core/test_trail.cpp
  core/test_seq_ring.cpp
  core/test_flat_index.cpp
  core/test_merge.cpp
  core/test_task_cycle.cpp
  core/test_odometry.cpp
  core/test_laying.cpp
  core/test_agent.cpp
  core/test_compass.cpp
  core/test_path_history.cpp
  core/test_reading.cpp
  core/test_sight.cpp
  core/test_free_space.cpp
  core/test_drift.cpp
  core/test_team_mates.cpp
  core/test_units.cpp)
target_link_libraries(test_core PRIVATE lost::core)
target_compile_definitions(test_core PRIVATE LOST_TEST_DATA="${PROJECT_SOURCE_DIR}/test/data")

lost_unit_test(test_report report/test_frames.cpp report/test_figures.cpp report/test_web_api.cpp)
target_link_libraries(test_report PRIVATE lost::report)

lost_unit_test(test_sim
  sim/test_map.cpp
  sim/test_wall_edges.cpp
  sim/test_world.cpp
  sim/test_scenario.cpp
  sim/test_controller_worlds.cpp
  sim/test_team.cpp)
target_link_libraries(test_sim PRIVATE lost::sim_world lost::team)
target_compile_definitions(test_sim PRIVATE LOST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")

lost_unit_test(test_agent agent/test_agent_config.cpp agent/test_trip_counter.cpp)
target_link_libraries(test_agent PRIVATE lost::agent_node)

lost_unit_test(test_monitor monitor/test_logs.cpp monitor/test_report.cpp monitor/test_web.cpp)
target_link_libraries(test_monitor PRIVATE lost::monitor PkgConfig::HTTPLIB)

lost_unit_test(test_dds_edge dds/test_convert.cpp dds/test_discovery_servers.cpp dds/test_interfaces.cpp dds/test_profiles.cpp dds/test_run_folder.cpp dds/test_wire_types.cpp)
target_link_libraries(test_dds_edge PRIVATE lost::dds)
target_compile_definitions(test_dds_edge PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")

lost_unit_test(test_common common/test_files.cpp common/test_rejection_digest.cpp)
target_link_libraries(test_common PRIVATE lost::common)

lost_unit_test(test_ros2
  ros2/test_odometry_increments.cpp
  ros2/test_scan_adapter.cpp
  ros2/test_ros2_params.cpp
  ros2/test_real_lasers.cpp
  ros2/test_wire_types.cpp)
target_link_libraries(test_ros2 PRIVATE lost::ros2_driver lost::sim_world)
