find_package(benchmark REQUIRED)
add_executable(llum_microbench NormalsBench.cpp)
target_link_libraries(llum_microbench PRIVATE llum::llum benchmark::benchmark benchmark::benchmark_main)

# The bunny's frames on the GPU renderer (uniform vs per-vertex material), for A/B runs.
if(LLUM_WITH_GL)
  add_executable(llum_framebench FrameBench.cpp)
  target_link_libraries(llum_framebench PRIVATE llum::llum benchmark::benchmark
    benchmark::benchmark_main)
endif()
