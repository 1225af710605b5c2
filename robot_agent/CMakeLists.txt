find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)

add_library(lost_agent_node STATIC src/agent_config.cpp src/agent_node.cpp src/trip_counter.cpp)
add_library(lost::agent_node ALIAS lost_agent_node)
target_include_directories(lost_agent_node PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_agent_node PUBLIC lost::dds lost::sim_world lost::ros2_driver lost::common
                      PRIVATE yaml-cpp PkgConfig::SYSTEMD $<BUILD_INTERFACE:lost::warnings>)

add_executable(lost-agent src/main.cpp)
target_link_libraries(lost-agent PRIVATE lost::agent_node CLI11::CLI11 lost::warnings)
