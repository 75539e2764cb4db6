# Each benchmark links the layers it measures (cmake/LlumLibrary.cmake), never the umbrella.
find_package(benchmark REQUIRED)
add_executable(llum_microbench NormalsBench.cpp)
target_link_libraries(llum_microbench PRIVATE llum_core benchmark::benchmark benchmark::benchmark_main)

# The bunny's frames on the GPU renderer (uniform vs per-vertex material), for A/B runs.
if(LLUM_WITH_GL)
  add_executable(llum_framebench FrameBench.cpp)
  target_link_libraries(llum_framebench PRIVATE llum_gl llum_scene benchmark::benchmark
    benchmark::benchmark_main)
endif()

# The trace at one pixel (llum/check/Trace.h): compiled, and with its context and links.
if(LLUM_WITH_GL)
  add_executable(llum_tracebench TraceBench.cpp)
  llum_use_checkout_paths(llum_tracebench)
  target_link_libraries(llum_tracebench PRIVATE llum_check llum_gl llum_scene benchmark::benchmark
    benchmark::benchmark_main)
endif()

# The confusion matrix of llum check over the labelled pairs: docs/check-confusion.md.
if(LLUM_WITH_GL)
  add_executable(llum_confusion Confusion.cpp)
  llum_use_checkout_paths(llum_confusion)
  target_link_libraries(llum_confusion PRIVATE llum_check nlohmann_json::nlohmann_json)
endif()
