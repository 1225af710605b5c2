add_executable(bench_trail bench_trail.cpp)
target_link_libraries(bench_trail PRIVATE lost::core benchmark::benchmark lost::warnings)
