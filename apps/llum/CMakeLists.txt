add_executable(llum_cli
  main.cpp
  Options.cpp
  RenderCommand.cpp
  NormalsCommand.cpp
  BenchCommand.cpp
  DemoCommand.cpp
  CompareCommand.cpp
  ExplainCommand.cpp
  CheckCommand.cpp
)
set_target_properties(llum_cli PROPERTIES OUTPUT_NAME llum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(llum_cli PRIVATE llum::llum CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(llum_cli PRIVATE -Wall -Wextra)
if(LLUM_BUILD_VIEWER)
  target_sources(llum_cli PRIVATE ViewCommand.cpp)
  target_compile_definitions(llum_cli PRIVATE LLUM_HAS_VIEWER)
  target_link_libraries(llum_cli PRIVATE llum_viewer)
endif()
install(TARGETS llum_cli EXPORT llumTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
