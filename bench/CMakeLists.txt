add_executable(bench_trail bench_trail.cpp)
target_link_libraries(bench_trail PRIVATE lost::core benchmark::benchmark lost::warnings)

add_executable(bench_world bench_world.cpp)
target_link_libraries(bench_world PRIVATE lost::sim_world benchmark::benchmark lost::warnings)
target_compile_definitions(bench_world PRIVATE LOST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
