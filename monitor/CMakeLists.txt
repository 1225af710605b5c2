# lost-monitor (the team's log and console) and lost-ctl (the operator's tool).
add_library(lost_monitor STATIC src/csv.cpp src/logs.cpp src/monitor_node.cpp src/report.cpp src/validate.cpp
                                src/web_console.cpp)
add_library(lost::monitor ALIAS lost_monitor)
target_include_directories(lost_monitor PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)   # Debian's libcpp-httplib-dev (the tests use it too)
target_link_libraries(lost_monitor PUBLIC lost::dds lost::core lost::report lost::common
                      PRIVATE PkgConfig::SYSTEMD PkgConfig::HTTPLIB $<BUILD_INTERFACE:lost::warnings>)

add_executable(lost-monitor src/main.cpp)
# The scenario (for --scenario) is read with the simulator's loader: the map and the shortest path.
target_link_libraries(lost-monitor PRIVATE lost::monitor lost::sim_world CLI11::CLI11 lost::warnings)

add_executable(lost-ctl src/ctl_main.cpp)
target_link_libraries(lost-ctl PRIVATE lost::dds lost::common CLI11::CLI11 lost::warnings)
