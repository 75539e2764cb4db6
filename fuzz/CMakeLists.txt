# libFuzzer targets (clang only: configure with -DLLUM_BUILD_FUZZERS=ON and CXX=clang++).
# scripts/fuzz.sh builds them, seeds their corpora and runs each for a bounded time.
foreach(target SceneParserFuzz ModelImportFuzz ObjRoundTripFuzz PngReadFuzz PlyRoundTripFuzz
    OwnReadersFuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE llum::llum)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(${target} llum_import)
endforeach()
# llum's PLY/OFF/STL readers are private to llum_io (src/io/Readers.h).
target_include_directories(OwnReadersFuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The student's GLSL read and instrumented: llum_glsl alone (glslang).
add_executable(GlslReadFuzz GlslReadFuzz.cpp)
target_link_libraries(GlslReadFuzz PRIVATE llum::llum_glsl)
target_link_options(GlslReadFuzz PRIVATE -fsanitize=fuzzer)
