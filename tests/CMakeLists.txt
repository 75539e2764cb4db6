find_package(GTest REQUIRED)
include(GoogleTest)

# Tiers, told apart by name: *Test needs no OpenGL at all (it passes with no EGL driver:
# `ctest -E GLTest`), *GLTest needs a context (llvmpipe in CI). Cli*Test drive the built
# `llum` binary. A CPU-only build (LLUM_WITH_GL=OFF) builds the tests of its layers.
set(LLUM_TEST_ENV
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache"
  "LLUM_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data"
  "LLUM_TEST_OUT=${CMAKE_BINARY_DIR}/test-output")

function(llum_test_target name)
  target_link_libraries(${name} PRIVATE llum::llum GTest::gtest GTest::gtest_main)
  add_dependencies(${name} llum_import llum_cli) # model imports run llum-import; Cli* run llum
  if(TARGET llum_student) # the student's program runs in llum-student (a build with GL)
    add_dependencies(${name} llum_student)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  llum_use_checkout_paths(${name}) # LLUM_TEST_DATA_DIR, LLUM_TEST_OUT_DIR, LLUM_BINARY
  if(LLUM_WITH_GL)
    target_compile_definitions(${name} PRIVATE LLUM_HAS_GL)
  endif()
  if(LLUM_BUILD_VIEWER)
    target_compile_definitions(${name} PRIVATE LLUM_HAS_VIEWER)
  endif()
endfunction()

function(llum_add_test name)
  add_executable(${name} ${ARGN})
  llum_test_target(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "${LLUM_TEST_ENV}")
endfunction()

# No OpenGL.
llum_add_test(MeshTest unit/MeshTest.cpp unit/NormalsTest.cpp unit/PrimitivesTest.cpp
  unit/SurfaceFactsTest.cpp
  unit/VertexCacheTest.cpp)
llum_add_test(SceneTest unit/SceneParserTest.cpp unit/CameraTest.cpp unit/SceneWriterTest.cpp
  unit/DocsTest.cpp unit/NamesTest.cpp unit/MessagesTest.cpp unit/ViewChoiceTest.cpp unit/NormalOverlayTest.cpp)
llum_add_test(IoTest unit/ModelImportTest.cpp unit/ObjExportTest.cpp unit/ImageTest.cpp
  unit/RealModelsTest.cpp
  unit/HostileInputTest.cpp
  unit/OwnReadersTest.cpp
  unit/SubprocessTest.cpp)
llum_add_test(LightingTest unit/LightingTest.cpp)
llum_add_test(LabTest unit/LabTest.cpp unit/LabSplitTest.cpp unit/LabEditsTest.cpp unit/LabInspectTest.cpp unit/GlslEsTest.cpp unit/LoopGuardTest.cpp
  unit/LabSessionTest.cpp unit/LabTraceViewTest.cpp
  unit/LabPictureClicksTest.cpp)
llum_add_test(SoftTest unit/SoftRasteriserTest.cpp unit/ImageCompareTest.cpp unit/ExplainTest.cpp)
# The CLI tier: the built `llum` on paths that need no OpenGL (the CPU backend, normals,
# compare, errors), in the CPU-only build too.
llum_add_test(CliTest cli/CliTest.cpp cli/CliErrorsTest.cpp cli/CliModelsTest.cpp cli/CliRun.cpp)
target_link_libraries(CliTest PRIVATE nlohmann_json::nlohmann_json)

if(LLUM_WITH_GL)
  # No context: the GL layers' logic that needs none.
  llum_add_test(GlObjectsTest unit/GlObjectsTest.cpp)
  target_link_libraries(GlObjectsTest PRIVATE PkgConfig::EPOXY)
  llum_add_test(CheckTest unit/CheckInterfaceTest.cpp unit/CheckReportJsonTest.cpp
    unit/CheckUseMappingTest.cpp unit/MoodleSubmissionsTest.cpp
    unit/RubricTest.cpp unit/SimilarityTest.cpp unit/PairOrderTest.cpp unit/BatchHtmlTest.cpp
    unit/CheckUninitialisedTest.cpp unit/StudentToolsTest.cpp)
  target_link_libraries(CheckTest PRIVATE PkgConfig::EPOXY)
  llum_add_test(LectureTest unit/LectureTest.cpp unit/RatioIntervalTest.cpp unit/BenchTest.cpp)
  target_link_libraries(LectureTest PRIVATE nlohmann_json::nlohmann_json)
  llum_add_test(GlslTest unit/GlslReadingTest.cpp unit/GlslInstrumentTest.cpp)

  # A context (llvmpipe in CI).
  llum_add_test(RendererGLTest gl/GlObjectsGLTest.cpp gl/GlRendererGLTest.cpp
    gl/UniformMaterialGLTest.cpp gl/ExactCullingGLTest.cpp gl/DeferredLightingGLTest.cpp gl/WorkCountersGLTest.cpp
    gl/GlTestUtil.cpp)
  target_link_libraries(RendererGLTest PRIVATE PkgConfig::EPOXY)
  llum_add_test(CrossCheckGLTest gl/CrossCheckGLTest.cpp gl/GlTestUtil.cpp)
  target_link_libraries(CrossCheckGLTest PRIVATE PkgConfig::EPOXY)
  # Every render runs in llum check's own child processes (no context in the test process).
  llum_add_test(CheckGLTest check/CheckGLTest.cpp check/CheckFixedLightGLTest.cpp
    check/CheckMistakesGLTest.cpp check/StudentCullingGLTest.cpp check/CheckWorkerGLTest.cpp)
  # llum-student --serve beside a context of the test's own, to compare their images.
  llum_add_test(CheckServerGLTest check/CheckServerGLTest.cpp)
  target_link_libraries(CheckServerGLTest PRIVATE PkgConfig::EPOXY)
  # llum check reading the program (its children make the contexts).
  llum_add_test(CheckProgramGLTest check/CheckProgramGLTest.cpp check/CheckProgramPairsGLTest.cpp)
  # The trace: the student's values at a pixel, checked against the drawn pixel bit for bit.
  llum_add_test(TraceGLTest check/TraceGLTest.cpp)
  target_link_libraries(TraceGLTest PRIVATE PkgConfig::EPOXY)
  llum_add_test(CliGLTest cli/CliRenderGLTest.cpp cli/CliDriverGLTest.cpp cli/CliSoftTest.cpp
    cli/CliHostileBatchTest.cpp cli/CliMoodleBatchTest.cpp
    cli/CliCheckTest.cpp cli/CliSwappedPairTest.cpp cli/CliRun.cpp)
  target_link_libraries(CliGLTest PRIVATE nlohmann_json::nlohmann_json)
  llum_add_test(LectureGLTest cli/LectureGLTest.cpp cli/CliRun.cpp)
  target_link_libraries(LectureGLTest PRIVATE nlohmann_json::nlohmann_json)
endif()

if(LLUM_BUILD_VIEWER)
  # A real window: each test case runs under an X server of its own (xvfb-run), so that ctest
  # can start a binary's cases first and run the other tests beside them, instead of one long
  # binary last and alone. The cases are read from the sources' TEST(Suite, Name) lines; each
  # server number starts at its own value, so that two cases started at once do not race.
  find_program(XVFB_RUN xvfb-run)
  if(NOT XVFB_RUN)
    message(STATUS "xvfb-run not found: the viewer's GL tests are built but not run (apt-get install xvfb xauth)")
  endif()
  set(LLUM_NEXT_DISPLAY 100)
  function(llum_add_window_test name)
    add_executable(${name} ${ARGN} cli/CliRun.cpp)
    llum_test_target(${name})
    target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
    if(NOT XVFB_RUN)
      return()
    endif()
    set(display ${LLUM_NEXT_DISPLAY})
    foreach(source ${ARGN})
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${source})
      file(STRINGS ${source} cases REGEX "^TEST\\([A-Za-z0-9_]+, *[A-Za-z0-9_]+\\)")
      file(STRINGS ${source} macros REGEX "^[ ]*(TEST|TEST_F|TEST_P|TYPED_TEST)[ ]*\\(")
      list(LENGTH cases found)
      list(LENGTH macros declared)
      if(NOT found EQUAL declared OR found EQUAL 0)
        message(FATAL_ERROR "${source}: ${declared} test macros, ${found} read as TEST(Suite, Name) "
                            "on one line: a window test must be written so, or ctest would not run it")
      endif()
      foreach(line ${cases})
        string(REGEX REPLACE "^TEST\\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+)\\).*" "\\1.\\2" case "${line}")
        add_test(NAME ${name}.${case}
          COMMAND ${XVFB_RUN} -a -n ${display} -s "-screen 0 1280x1024x24"
                  $<TARGET_FILE:${name}> --gtest_filter=${case})
        # COST: started first (ctest runs the costliest first), so no window test is left to
        # run alone at the end. RESOURCE_LOCK: one binary's cases run one at a time (beside
        # the other tiers' tests), as the whole binary did: the "yours" view's student program
        # has wall-clock limits of its own (2 s a frame) that two windows at once can miss.
        set_tests_properties(${name}.${case} PROPERTIES ENVIRONMENT "${LLUM_TEST_ENV}"
          COST 100 RESOURCE_LOCK ${name})
        math(EXPR display "${display} + 1")
      endforeach()
    endforeach()
    set(LLUM_NEXT_DISPLAY ${display} PARENT_SCOPE)
  endfunction()
  llum_add_window_test(ViewerGLTest viewer/ViewerGLTest.cpp viewer/ViewerLangGLTest.cpp)
  # The "yours" view (llum view --shaders): a binary of its own, so it runs alone as well.
  llum_add_window_test(ViewerYoursGLTest viewer/ViewerYoursGLTest.cpp)
endif()
