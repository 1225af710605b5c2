# Robot bodies behind one Driver interface; sim/ is the 2-D world simulator.
add_library(lost_drivers INTERFACE)
add_library(lost::drivers ALIAS lost_drivers)
target_include_directories(lost_drivers INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_drivers INTERFACE lost::core)

add_library(lost_sim_world STATIC
  sim/src/distance_field.cpp
  sim/src/map.cpp
  sim/src/params_yaml.cpp
  sim/src/read_file.cpp
  sim/src/scenario.cpp
  sim/src/shortest_path.cpp
  sim/src/sim_driver.cpp
  sim/src/solo_sim_driver.cpp
  sim/src/wall_edges.cpp
  sim/src/world.cpp)
add_library(lost::sim_world ALIAS lost_sim_world)
target_include_directories(lost_sim_world PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sim/include>)
target_link_libraries(lost_sim_world PUBLIC lost::drivers lost::core PRIVATE yaml-cpp $<BUILD_INTERFACE:lost::warnings>)
set_target_properties(lost_sim_world PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ros2/: a ROS 2 base over Fast DDS, with ROS 2's conventions and its own
# copy of the messages (idl/ros2); no ROS installed.
add_library(lost_ros2_driver STATIC
  ros2/src/convert.cpp
  ros2/src/odometry_increments.cpp
  ros2/src/ros2_driver.cpp
  ros2/src/ros2_node.cpp
  ros2/src/wire_types.cpp
  ros2/src/ros2_params.cpp
  ros2/src/safety_stop.cpp
  ros2/src/scan_adapter.cpp)
add_library(lost::ros2_driver ALIAS lost_ros2_driver)
target_include_directories(lost_ros2_driver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/ros2/include>)
target_link_libraries(lost_ros2_driver PUBLIC lost::drivers lost::core lost::ros2_idl PRIVATE spdlog::spdlog $<BUILD_INTERFACE:lost::warnings>)
