find_package(benchmark REQUIRED)
add_executable(llum_microbench NormalsBench.cpp)
target_link_libraries(llum_microbench PRIVATE llum::llum benchmark::benchmark benchmark::benchmark_main)
