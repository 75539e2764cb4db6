# The `llum` command: one thin file per subcommand over the library. Without OpenGL
# (LLUM_WITH_GL=OFF) it has the commands that need none: render --backend cpu, normals,
# compare, explain.
add_executable(llum_cli
  main.cpp
  Options.cpp
  RenderCommand.cpp
  NormalsCommand.cpp
  CompareCommand.cpp
  ExplainCommand.cpp
)
if(LLUM_WITH_GL)
  target_sources(llum_cli PRIVATE
    BenchCommand.cpp
    DemoCommand.cpp
    FiguresCommand.cpp
    ExperimentCommand.cpp
    CheckCommand.cpp
  )
  target_compile_definitions(llum_cli PRIVATE LLUM_HAS_GL)
endif()
target_include_directories(llum_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(llum_cli PROPERTIES OUTPUT_NAME llum RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(llum_cli PRIVATE llum::llum CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(llum_cli PRIVATE -Wall -Wextra)
add_dependencies(llum_cli llum_import) # Assimp reads in llum-import
if(TARGET llum_student) # the viewer draws the student's program in llum-student
  add_dependencies(llum_cli llum_student)
endif()
if(LLUM_BUILD_VIEWER)
  target_sources(llum_cli PRIVATE ViewCommand.cpp)
  target_compile_definitions(llum_cli PRIVATE LLUM_HAS_VIEWER)
  target_link_libraries(llum_cli PRIVATE llum_viewer)
endif()
install(TARGETS llum_cli EXPORT llumTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
