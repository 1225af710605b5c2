lost_unit_test(test_core
  core/test_transform.cpp
  core/test_trail.cpp
  core/test_merge.cpp
  core/test_task_cycle.cpp
  core/test_odometry.cpp
  core/test_laying.cpp
  core/test_agent.cpp)
target_link_libraries(test_core PRIVATE lost::core)
