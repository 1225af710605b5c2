# The robot's mind: plain C++ on Eigen. No DDS, no I/O, no threads, no wall clock.
add_library(lost_core STATIC
  src/agent.cpp
  src/compass.cpp
  src/controller.cpp
  src/drift.cpp
  src/free_space.cpp
  src/laying.cpp
  src/merge.cpp
  src/odometry.cpp
  src/path_history.cpp
  src/reading.cpp
  src/sight.cpp
  src/params.cpp
  src/task_cycle.cpp
  src/team_mates.cpp
  src/trail.cpp
  src/transform.cpp
  src/units.cpp)
add_library(lost::core ALIAS lost_core)
target_include_directories(lost_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:lost::warnings>)
set_target_properties(lost_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
