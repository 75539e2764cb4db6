# libFuzzer targets (clang only: configure with -DLLUM_BUILD_FUZZERS=ON and CXX=clang++).
# scripts/fuzz.sh builds them, seeds their corpora and runs each for a bounded time. Each
# links only the layer it fuzzes; those layers, and only those, carry libFuzzer's coverage
# instrumentation (the rest of the build, the tests included, is the plain sanitizer build).
foreach(layer llum_core llum_io llum_scene llum_glsl llum_check)
  target_compile_options(${layer} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

function(llum_add_fuzzer name layer)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${layer})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

llum_add_fuzzer(SceneParserFuzz llum::llum_scene)
foreach(target ModelImportFuzz ObjRoundTripFuzz PngReadFuzz PlyRoundTripFuzz OwnReadersFuzz)
  llum_add_fuzzer(${target} llum::llum_io)
  add_dependencies(${target} llum_import) # model imports run llum-import
endforeach()
add_dependencies(SceneParserFuzz llum_import) # a scene's model files too
# FuzzUtil.h, which every fuzzer but GlslReadFuzz includes, names llum_io's model import.
target_link_libraries(SceneParserFuzz PRIVATE llum::llum_io)
# llum's PLY/OFF/STL readers are private to llum_io (src/io/Readers.h): its private tier.
target_link_libraries(OwnReadersFuzz PRIVATE llum_io_private)
# The student's GLSL read and instrumented: llum_glsl alone (glslang).
llum_add_fuzzer(GlslReadFuzz llum::llum_glsl)
# The readers of a student's text and the batch's walker are private to llum_check
# (src/check/CheckInternal.h).
foreach(target CheckTextFuzz BatchWalkFuzz)
  llum_add_fuzzer(${target} llum_check_private)
  target_link_libraries(${target} PRIVATE llum_io)
endforeach()
