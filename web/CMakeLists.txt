# The page's module (cmake/Web.cmake includes this under emscripten): llum_io without Assimp,
# and llum.js + llum.wasm, written with the page's static files into ${CMAKE_BINARY_DIR}/site.
# The module draws with llum_gl's GlRenderer on WebGL2 (WebGl.cpp makes the context; WebGL 2
# only, -s*_WEBGL_VERSION) or with llum_soft, the CPU reference.

# llum_io for the page: src/io's portable sources (Sources.cmake: OBJ, PLY, OFF and STL with
# llum's own readers, MTL through tinyobjloader compiled here, PNG). Assimp, which reads the
# other formats in a child process natively, the page has neither of: NoAssimp.cpp reads PLY,
# OFF and STL with llum's readers and makes any other format an error that says so.
set(LLUM_IO ${PROJECT_SOURCE_DIR}/src/io)
include(${LLUM_IO}/Sources.cmake)
llum_add_layer(llum_io
  ${LLUM_IO_PORTABLE_SOURCES}
  src/NoAssimp.cpp
  src/TinyObjLoader.cpp
)
target_include_directories(llum_io PRIVATE ${LLUM_IO})
target_link_libraries(llum_io PUBLIC llum_core PRIVATE tinyobjloader::tinyobjloader PkgConfig::STB)

set(LLUM_SITE ${CMAKE_BINARY_DIR}/site)
# The student's pair (StudentPair.cpp) and `llum check` in the page (InPageCheck.cpp): llum
# check's sources compiled here from src/check, without what runs child processes, batches
# and archives (Children.cpp, CheckWorker.cpp, StudentServer.cpp, Batch*.cpp, ...):
# InPageJobs.cpp runs its jobs in this process on the page's WebGL2 context instead.
set(LLUM_CHECK ${PROJECT_SOURCE_DIR}/src/check)
set(LLUM_CHECK_IN_PAGE Interface.cpp UseMapping.cpp Probes.cpp StudentRenderer.cpp Variants.cpp
  Introspect.cpp Diagnosis.cpp Fit.cpp StudentProgram.cpp Check.cpp Report.cpp Trace.cpp
  ProgramJudge.cpp ProgramConstants.cpp Hostile.cpp Rubric.cpp TraceReport.cpp)
list(TRANSFORM LLUM_CHECK_IN_PAGE PREPEND ${LLUM_CHECK}/)
# src/check's designated initialisers leave trailing fields to their defaults on purpose (its
# native target is not built with -Wextra).
set_source_files_properties(${LLUM_CHECK_IN_PAGE} PROPERTIES
  COMPILE_OPTIONS -Wno-missing-field-initializers)
add_executable(llum_web src/Lab.cpp src/LabViews.cpp src/WebGl.cpp src/Bindings.cpp
  src/StudentPair.cpp src/StudentBindings.cpp src/InPageJobs.cpp src/InPageCheck.cpp
  ${LLUM_CHECK_IN_PAGE}
  ${PROJECT_SOURCE_DIR}/src/lecture/LectureScenes.cpp)
target_include_directories(llum_web PRIVATE ${PROJECT_SOURCE_DIR}/src ${LLUM_CHECK}
  ${PROJECT_SOURCE_DIR}/src/gl)
target_link_libraries(llum_web PRIVATE llum_gl llum_glsl llum_soft llum_lab llum_scene llum_io
  llum_core nlohmann_json::nlohmann_json)
target_compile_options(llum_web PRIVATE -Wall -Wextra -Wpedantic)
# The files the page's scene list names, at the paths the command line reads them from (the
# lecture's bunny) or under /scenes (docs/scenes), so that messages and results match.
set(LLUM_BUNNY /usr/share/glmark2/models/bunny.obj)
target_link_options(llum_web PRIVATE
  --bind -sMODULARIZE=1 -sEXPORT_NAME=createLlum -sALLOW_MEMORY_GROWTH=1
  -sMAXIMUM_MEMORY=1GB -sEXPORTED_RUNTIME_METHODS=FS -sENVIRONMENT=web
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  "SHELL:--embed-file ${LLUM_BUNNY}@${LLUM_BUNNY}"
  "SHELL:--embed-file ${PROJECT_SOURCE_DIR}/docs/scenes@/scenes")
set_target_properties(llum_web PROPERTIES OUTPUT_NAME llum SUFFIX .js
  RUNTIME_OUTPUT_DIRECTORY ${LLUM_SITE})
file(GLOB_RECURSE LLUM_WEB_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/scenes/*.json)
set_property(TARGET llum_web APPEND PROPERTY LINK_DEPENDS ${LLUM_BUNNY} ${LLUM_WEB_SCENES})

foreach(file index.html page.js page.css editor.js)
  configure_file(site/${file} ${LLUM_SITE}/${file} COPYONLY)
endforeach()
