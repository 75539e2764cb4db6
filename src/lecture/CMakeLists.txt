# llum_lecture: the lecture made visible. Figures, experiments, the cost sweep, the gallery
# page and plots.
llum_add_layer(llum_lecture
  LectureScenes.cpp
  Plot.cpp
  Gallery.cpp
  Figures.cpp
  Experiments.cpp
  Sweep.cpp
  RatioInterval.cpp
  Bench.cpp
)
target_link_libraries(llum_lecture PUBLIC llum_core llum_gl PRIVATE llum_scene llum_io llum_soft nlohmann_json::nlohmann_json)
