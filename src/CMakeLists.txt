# The library, one target per layer (docs/architecture.md draws them):
#
#   llum_core   <- llum_io <- llum_scene <- llum_soft
#        ^                        ^
#        +------ llum_gl <--------+------ llum_check, llum_lecture
#        +------ llum_glsl (glslang) <---- llum_check
#        +------ llum_lab (the front ends' interaction model, no GL; on llum_soft too)
#
# llum::llum is the umbrella of the exported package: every layer that was built.
include(${PROJECT_SOURCE_DIR}/cmake/LlumLibrary.cmake)

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(scene)
add_subdirectory(soft)
add_subdirectory(lab)
set(LLUM_LAYERS llum_core llum_io llum_scene llum_soft llum_lab)
if(LLUM_WITH_GL)
  add_subdirectory(gl)
  add_subdirectory(glsl)
  add_subdirectory(check)
  add_subdirectory(lecture)
  list(APPEND LLUM_LAYERS llum_gl llum_glsl llum_check llum_lecture)
endif()

add_library(llum INTERFACE)
add_library(llum::llum ALIAS llum)
target_link_libraries(llum INTERFACE ${LLUM_LAYERS})
install(TARGETS llum EXPORT llumTargets)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/llum DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
