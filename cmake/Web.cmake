# The web build, included by the top-level CMakeLists.txt under emscripten's toolchain
# (`emcmake cmake`, scripts/web.sh): llum_core, llum_io without Assimp, llum_scene, llum_soft,
# llum_lab, llum_gl (WebGL2), llum_glsl (on glslang built with emscripten:
# web/GlslangWasm.cmake), llum_check without child processes and llum_lecture's scenes, each
# from its own CMakeLists (the page's subset under if(EMSCRIPTEN) there), and the page's
# module. The header-only dependencies are Debian's, from /usr/include, each folder linked
# alone into the build tree so that no native system header can shadow emscripten's.
include(GNUInstallDirs)
set(LLUM_WEB_HEADERS ${CMAKE_BINARY_DIR}/web-headers)
file(MAKE_DIRECTORY ${LLUM_WEB_HEADERS})
foreach(entry glm nlohmann tiny_obj_loader.h)
  if(NOT EXISTS /usr/include/${entry})
    message(FATAL_ERROR "/usr/include/${entry} is missing: scripts/setup.sh --deps-only installs it")
  endif()
  file(CREATE_LINK /usr/include/${entry} ${LLUM_WEB_HEADERS}/${entry} SYMBOLIC)
endforeach()

# The imported targets the layers' CMakeLists name, as header-only interfaces.
add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm INTERFACE ${LLUM_WEB_HEADERS})
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json INTERFACE ${LLUM_WEB_HEADERS})
add_library(tinyobjloader::tinyobjloader INTERFACE IMPORTED)
target_include_directories(tinyobjloader::tinyobjloader INTERFACE ${LLUM_WEB_HEADERS})
add_library(PkgConfig::STB INTERFACE IMPORTED)
target_include_directories(PkgConfig::STB INTERFACE /usr/include/stb)
add_library(Threads::Threads INTERFACE IMPORTED) # no threads: hardware_concurrency() is 1

# llum reports what a user got wrong by throwing llum::Error: the page catches it.
add_compile_options(-fexceptions)
add_link_options(-fexceptions)

include(${PROJECT_SOURCE_DIR}/cmake/LlumLibrary.cmake)
add_subdirectory(src/core)
add_subdirectory(src/io)
add_subdirectory(src/scene)
add_subdirectory(src/soft)
add_subdirectory(src/lab)
add_subdirectory(src/gl)
include(${PROJECT_SOURCE_DIR}/web/GlslangWasm.cmake)
add_subdirectory(src/glsl)
add_subdirectory(src/check)
add_subdirectory(src/lecture)
add_subdirectory(web)
