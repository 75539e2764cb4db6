add_executable(llum_cli
  main.cpp
  Options.cpp
  Progress.cpp
  RenderCommand.cpp
  NormalsCommand.cpp
  BenchCommand.cpp
  DemoCommand.cpp
  CompareCommand.cpp
  ExplainCommand.cpp
  FiguresCommand.cpp
  ExperimentCommand.cpp
  BenchSweep.cpp
  lecture/BitmapFont.cpp
  lecture/Composite.cpp
  lecture/Plot.cpp
  lecture/Apng.cpp
  lecture/LectureScenes.cpp
  lecture/Gallery.cpp
  lecture/Figures.cpp
  lecture/Experiments.cpp
  lecture/Sweep.cpp
  CheckCommand.cpp
)
find_package(ZLIB REQUIRED)
target_include_directories(llum_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(llum_cli PROPERTIES OUTPUT_NAME llum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(llum_cli PRIVATE llum::llum CLI11::CLI11 nlohmann_json::nlohmann_json
  PkgConfig::STB ZLIB::ZLIB)
target_compile_options(llum_cli PRIVATE -Wall -Wextra)
add_dependencies(llum_cli llum_import) # reads models with Assimp through it
if(LLUM_BUILD_VIEWER)
  target_sources(llum_cli PRIVATE ViewCommand.cpp)
  target_compile_definitions(llum_cli PRIVATE LLUM_HAS_VIEWER)
  target_link_libraries(llum_cli PRIVATE llum_viewer)
endif()
install(TARGETS llum_cli EXPORT llumTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
