# lost-sim: N core Agents, N bodies in one World, an in-memory lossy broadcast.
add_library(lost_team STATIC src/bus.cpp src/outputs.cpp src/parallel_for.cpp src/report_recording.cpp src/team.cpp src/trace.cpp)
add_library(lost::team ALIAS lost_team)
target_include_directories(lost_team PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_team PUBLIC lost::sim_world lost::core lost::report PRIVATE lost::common $<BUILD_INTERFACE:lost::warnings>)

add_executable(lost-sim src/main.cpp)
target_link_libraries(lost-sim PRIVATE lost::team lost::common CLI11::CLI11 lost::warnings)
