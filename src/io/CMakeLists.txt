# llum_io: files. PNG/APNG/JPEG, OBJ/PLY readers and writers, model import (Assimp in the
# llum-import child program), atomic files. llum's own PLY/OFF/STL readers are the page's and
# are built here too, so that the tests can hold them to Assimp's result.
include(Sources.cmake)
if(EMSCRIPTEN)
  # The page's llum_io (cmake/Web.cmake): the portable sources, MTL through tinyobjloader
  # compiled here (TinyObjLoader.cpp), and no Assimp, which reads the other formats in a child
  # process natively: the page has neither, so NoAssimp.cpp reads PLY, OFF and STL with llum's
  # readers and makes any other format an error that says so.
  llum_add_layer(llum_io
    ${LLUM_IO_PORTABLE_SOURCES}
    NoAssimp.cpp
    TinyObjLoader.cpp
  )
  target_link_libraries(llum_io PUBLIC llum_core PRIVATE tinyobjloader::tinyobjloader PkgConfig::STB)
  return()
endif()

llum_add_layer(llum_io
  ${LLUM_IO_PORTABLE_SOURCES}
  Apng.cpp
  AssimpReader.cpp
  ImportChild.cpp
  Subprocess.cpp
  Progress.cpp
  Watchdog.cpp
  CpuTime.cpp
  ImporterPath.cpp
  ObjExport.cpp
  MeshExport.cpp
)
target_link_libraries(llum_io PUBLIC llum_core
  PRIVATE assimp::assimp tinyobjloader::tinyobjloader PkgConfig::STB ZLIB::ZLIB)
set_source_files_properties(ImporterPath.cpp PROPERTIES COMPILE_DEFINITIONS
  "LLUM_IMPORTER_BUILT=\"${PROJECT_BINARY_DIR}/llum-import\";LLUM_IMPORTER_INSTALLED=\"${CMAKE_INSTALL_FULL_LIBEXECDIR}/llum/llum-import\"")

# llum-import: Assimp in a child process of its own (ImportChild.cpp says why). Built beside
# `llum`, installed in libexec; the library looks for it there (and LLUM_IMPORTER).
add_executable(llum_import ImporterMain.cpp)
set_target_properties(llum_import PROPERTIES OUTPUT_NAME llum-import
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(llum_import PRIVATE llum_io)
target_compile_options(llum_import PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS llum_import RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/llum)

# stb_image's stbi__getn copies zero bytes into a null buffer (memcpy(NULL, p, 0)) on some
# malformed PNGs: undefined by the letter of memcpy's nonnull attribute, harmless (ASan still
# stops any real write). PngReadFuzz found it once UBSan stopped the fuzzers (2026-12-22). That
# one check is recoverable in the file that compiles stb, so that fuzz/ubsan.supp can name
# stb_image.h alone; every other report still stops the run (halt_on_error=1).
if(LLUM_SANITIZE MATCHES "undefined")
  set_source_files_properties(Png.cpp PROPERTIES COMPILE_OPTIONS -fsanitize-recover=nonnull-attribute)
endif()
