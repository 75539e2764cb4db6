# libFuzzer targets (clang only: configure with -DLLUM_BUILD_FUZZERS=ON and CXX=clang++).
# scripts/fuzz.sh builds them, seeds their corpora and runs each for a bounded time.
foreach(target SceneParserFuzz ModelImportFuzz ObjRoundTripFuzz PngReadFuzz PlyRoundTripFuzz
    OwnReadersFuzz CheckTextFuzz BatchWalkFuzz)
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
# The readers of a student's text and the batch's walker are private to llum_check
# (src/check/CheckInternal.h).
target_include_directories(CheckTextFuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(CheckTextFuzz PRIVATE PkgConfig::EPOXY)
target_include_directories(BatchWalkFuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
