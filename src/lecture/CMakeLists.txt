# llum_lecture: the lecture made visible. Figures, experiments, the cost sweep, the gallery
# page and plots.
if(EMSCRIPTEN)
  # The page's llum_lecture (cmake/Web.cmake): the lecture's scenes, which the page lists.
  llum_add_layer(llum_lecture LectureScenes.cpp)
  target_link_libraries(llum_lecture PUBLIC llum_core PRIVATE llum_scene)
  return()
endif()
llum_add_layer(llum_lecture
  LectureScenes.cpp
  Plot.cpp
  Gallery.cpp
  Figures.cpp
  Experiments.cpp
  Sweep.cpp
  RatioInterval.cpp
  Bench.cpp
  BenchSweep.cpp
  Demo.cpp
)
# Public: nlohmann_json, which llum/lecture/Gallery.h includes.
target_link_libraries(llum_lecture PUBLIC llum_core llum_gl nlohmann_json::nlohmann_json
  PRIVATE llum_scene llum_io llum_soft)
