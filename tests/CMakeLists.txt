find_package(GTest REQUIRED)
include(GoogleTest)

# Tiers, told apart by name: *Test needs no GL, *GLTest needs a context (llvmpipe in CI),
# CliTest drives the built `llum` binary. `ctest -E GLTest` runs where there is no GL.
set(LLUM_TEST_ENV
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache"
  "LLUM_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data"
  "LLUM_TEST_OUT=${CMAKE_BINARY_DIR}/test-output")

function(llum_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE llum::llum GTest::gtest GTest::gtest_main)
  add_dependencies(${name} llum_import) # model imports run it
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_compile_definitions(${name} PRIVATE
    LLUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    LLUM_TEST_OUT_DIR="${CMAKE_BINARY_DIR}/test-output"
    LLUM_BINARY="$<TARGET_FILE:llum_cli>")
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "${LLUM_TEST_ENV}")
endfunction()

llum_add_test(MeshTest unit/MeshTest.cpp unit/NormalsTest.cpp unit/PrimitivesTest.cpp
  unit/VertexCacheTest.cpp)
llum_add_test(SceneTest unit/SceneParserTest.cpp unit/CameraTest.cpp unit/SceneWriterTest.cpp)
llum_add_test(IoTest unit/ModelImportTest.cpp unit/ObjExportTest.cpp unit/ImageTest.cpp
  unit/HostileInputTest.cpp)
llum_add_test(LightingTest unit/LightingTest.cpp)
llum_add_test(SoftTest unit/SoftRasteriserTest.cpp unit/ImageCompareTest.cpp unit/ExplainTest.cpp)
llum_add_test(RendererGLTest gl/GlObjectsGLTest.cpp gl/GlRendererGLTest.cpp
  gl/UniformMaterialGLTest.cpp gl/GlTestUtil.cpp)
target_link_libraries(RendererGLTest PRIVATE PkgConfig::EPOXY)
llum_add_test(CrossCheckGLTest gl/CrossCheckGLTest.cpp gl/GlTestUtil.cpp)
llum_add_test(CheckTest unit/CheckInterfaceTest.cpp)
target_link_libraries(CheckTest PRIVATE PkgConfig::EPOXY)
# Every render runs in llum check's own child processes (no context in the test process).
llum_add_test(CheckGLTest check/CheckGLTest.cpp check/CheckFixedLightGLTest.cpp
  check/CheckMistakesGLTest.cpp)
llum_add_test(CliTest cli/CliTest.cpp cli/CliErrorsTest.cpp cli/CliSoftTest.cpp cli/CliRun.cpp
  cli/CliCheckTest.cpp)
add_dependencies(CliTest llum_cli)
target_link_libraries(CliTest PRIVATE nlohmann_json::nlohmann_json)
llum_add_test(LectureGLTest cli/LectureGLTest.cpp cli/CliRun.cpp)
add_dependencies(LectureGLTest llum_cli)
target_link_libraries(LectureGLTest PRIVATE nlohmann_json::nlohmann_json)

if(LLUM_BUILD_VIEWER)
  target_compile_definitions(CliTest PRIVATE LLUM_HAS_VIEWER)
  llum_add_test(ViewerTest viewer/ViewerTest.cpp)
  target_link_libraries(ViewerTest PRIVATE llum_viewer)

  # A real window: the whole binary runs under xvfb-run (one X server for all its tests).
  find_program(XVFB_RUN xvfb-run)
  add_executable(ViewerGLTest viewer/ViewerGLTest.cpp cli/CliRun.cpp)
  target_link_libraries(ViewerGLTest PRIVATE llum::llum GTest::gtest GTest::gtest_main
    nlohmann_json::nlohmann_json)
  target_include_directories(ViewerGLTest PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(ViewerGLTest PRIVATE
    LLUM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    LLUM_TEST_OUT_DIR="${CMAKE_BINARY_DIR}/test-output"
    LLUM_BINARY="$<TARGET_FILE:llum_cli>")
  add_dependencies(ViewerGLTest llum_cli)
  if(XVFB_RUN)
    add_test(NAME ViewerGLTest
      COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:ViewerGLTest>)
    set_tests_properties(ViewerGLTest PROPERTIES ENVIRONMENT "${LLUM_TEST_ENV}")
  else()
    message(STATUS "xvfb-run not found: ViewerGLTest is built but not run (apt-get install xvfb xauth)")
  endif()
endif()
