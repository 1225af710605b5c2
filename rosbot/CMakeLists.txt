# lost-rosbot: one robot of a scenario, simulated, exposed as a ROS 2 base.
add_library(lost_rosbot STATIC src/rosbot.cpp)
add_library(lost::rosbot ALIAS lost_rosbot)
target_include_directories(lost_rosbot PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_rosbot PUBLIC lost::ros2_driver lost::sim_world PRIVATE spdlog::spdlog $<BUILD_INTERFACE:lost::warnings>)

add_executable(lost-rosbot src/main.cpp)
target_link_libraries(lost-rosbot PRIVATE lost::rosbot lost::common CLI11::CLI11 lost::warnings)
