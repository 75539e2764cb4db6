# llum_soft: the CPU reference renderer and `explain` (no OpenGL).
llum_add_layer(llum_soft
  Pipeline.cpp
  SoftRenderer.cpp
  Explain.cpp
)
target_link_libraries(llum_soft PUBLIC llum_core PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
