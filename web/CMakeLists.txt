# The page's module (cmake/Web.cmake includes this under emscripten): llum.js + llum.wasm,
# written with the page's static files into ${CMAKE_BINARY_DIR}/site. The module draws with
# llum_gl's GlRenderer on WebGL2 (WebGl.cpp makes the context; WebGL 2 only,
# -s*_WEBGL_VERSION) or with llum_soft, the CPU reference; the student's pair
# (StudentPair.cpp) with llum_check's binder. Like any front end it includes the layers'
# public headers alone (include/llum/<layer>/).
set(LLUM_SITE ${CMAKE_BINARY_DIR}/site)
add_executable(llum_web src/Lab.cpp src/WebGl.cpp src/Bindings.cpp
  src/StudentPair.cpp src/StudentBindings.cpp src/InPageCheck.cpp)
target_link_libraries(llum_web PRIVATE llum_gl llum_check llum_lecture llum_soft llum_lab
  llum_scene llum_io llum_core nlohmann_json::nlohmann_json)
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
