find_package(GTest REQUIRED)
include(GoogleTest)

# Tiers, told apart by name: *Test needs no OpenGL at all (it passes with no EGL driver:
# `ctest -E GLTest`), *GLTest needs a context (llvmpipe in CI). Cli*Test drive the built
# `llum` binary. A CPU-only build (LLUM_WITH_GL=OFF) builds the tests of its layers.
set(LLUM_TEST_ENV
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache"
  "LLUM_TEST_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data"
  "LLUM_TEST_OUT=${CMAKE_BINARY_DIR}/test-output")

# Each test links the layers it tests, named after LAYERS (llum_core, llum_check_private: a
# layer's private tier, src/<layer>/, for that layer's own tests), never the umbrella: a header
# of a layer it does not link does not compile (cmake/LlumLibrary.cmake).
function(llum_test_target name)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  add_dependencies(${name} llum_import llum_cli) # model imports run llum-import; Cli* run llum
  if(TARGET llum_student) # the student's program runs in llum-student (a build with GL)
    add_dependencies(${name} llum_student)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  llum_use_checkout_paths(${name}) # LLUM_TEST_DATA_DIR, LLUM_TEST_OUT_DIR, LLUM_BINARY
  if(LLUM_WITH_GL)
    target_compile_definitions(${name} PRIVATE LLUM_HAS_GL)
  endif()
  if(LLUM_BUILD_VIEWER)
    target_compile_definitions(${name} PRIVATE LLUM_HAS_VIEWER)
  endif()
endfunction()

# llum_add_test(NAME SOURCES... LAYERS TARGETS...)
function(llum_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "LAYERS")
  if(NOT ARG_LAYERS)
    message(FATAL_ERROR "${name}: name the layers it tests after LAYERS")
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  llum_test_target(${name} ${ARG_LAYERS})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "${LLUM_TEST_ENV}")
endfunction()

# The layering (docs/architecture.md): the tree follows the layers' order (scripts/dev/
# check-layers.py, and its own test on a tree with every breach), and the include roots refuse
# a header of a layer a target does not link and a private header from outside its layer: the
# probes below are never built by `all`, and their build must fail on that very include (GCC's
# and clang's words).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME LayersTest COMMAND Python3::Interpreter
  ${PROJECT_SOURCE_DIR}/scripts/dev/check-layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME LayersSelfTest COMMAND Python3::Interpreter
  ${PROJECT_SOURCE_DIR}/scripts/dev/check-layers.py --selftest)
set_tests_properties(LayersSelfTest PROPERTIES PASS_REGULAR_EXPRESSION "9 of 9 breaches found")
add_executable(LayerProbeGlFromCore EXCLUDE_FROM_ALL layers/GlFromCore.cpp)
target_link_libraries(LayerProbeGlFromCore PRIVATE llum_core)
add_test(NAME LayerRootsTest.GlFromCore
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target LayerProbeGlFromCore)
set_tests_properties(LayerRootsTest.GlFromCore PROPERTIES
  PASS_REGULAR_EXPRESSION "GlFromCore.cpp:5:[0-9]+: fatal error: '?llum/gl/Program.h'?(: No such file| file not found)")
if(LLUM_WITH_GL)
  add_executable(LayerProbePrivateFromOutside EXCLUDE_FROM_ALL layers/PrivateFromOutside.cpp)
  target_link_libraries(LayerProbePrivateFromOutside PRIVATE llum_check)
  add_test(NAME LayerRootsTest.PrivateFromOutside
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target LayerProbePrivateFromOutside)
  set_tests_properties(LayerRootsTest.PrivateFromOutside PROPERTIES PASS_REGULAR_EXPRESSION
    "PrivateFromOutside.cpp:4:[0-9]+: fatal error: '?check/CheckInternal.h'?(: No such file| file not found)")
endif()

# No OpenGL.
llum_add_test(MeshTest unit/MeshTest.cpp unit/NormalsTest.cpp unit/PrimitivesTest.cpp
  unit/SurfaceFactsTest.cpp
  unit/VertexCacheTest.cpp
  LAYERS llum_core)
llum_add_test(SceneTest unit/SceneParserTest.cpp unit/CameraTest.cpp unit/SceneWriterTest.cpp
  unit/DocsTest.cpp unit/NamesTest.cpp unit/MessagesTest.cpp unit/ViewChoiceTest.cpp unit/NormalOverlayTest.cpp
  LAYERS llum_scene_private llum_soft)
llum_add_test(IoTest unit/ModelImportTest.cpp unit/ObjExportTest.cpp unit/ImageTest.cpp
  unit/RealModelsTest.cpp
  unit/HostileInputTest.cpp
  unit/OwnReadersTest.cpp
  unit/SubprocessTest.cpp unit/IoProgressTest.cpp
  LAYERS llum_io_private llum_scene llum_soft)
llum_add_test(LightingTest unit/LightingTest.cpp LAYERS llum_core)
llum_add_test(LabTest unit/LabTest.cpp unit/LabSplitTest.cpp unit/LabEditsTest.cpp unit/LabInspectTest.cpp
  unit/LabSessionTest.cpp unit/LabTraceViewTest.cpp
  unit/LabPictureClicksTest.cpp unit/LabControlsTest.cpp unit/LabWindowTextTest.cpp
  unit/LabVectorLabelsTest.cpp unit/LabSceneSyncTest.cpp
  LAYERS llum_lab llum_scene)
llum_add_test(SoftTest unit/SoftRasteriserTest.cpp unit/ImageCompareTest.cpp unit/ExplainTest.cpp
  LAYERS llum_soft_private)
# The CLI tier: the built `llum` on paths that need no OpenGL (the CPU backend, normals,
# compare, errors), in the CPU-only build too.
llum_add_test(CliTest cli/CliTest.cpp cli/CliErrorsTest.cpp cli/CliModelsTest.cpp cli/CliRun.cpp
  LAYERS nlohmann_json::nlohmann_json) # the built `llum` alone

if(LLUM_WITH_GL)
  # No context: the GL layers' logic that needs none.
  llum_add_test(GlObjectsTest unit/GlObjectsTest.cpp LAYERS llum_gl)
  llum_add_test(CheckTest unit/CheckInterfaceTest.cpp unit/CheckReportJsonTest.cpp
    unit/CheckUseMappingTest.cpp unit/MoodleSubmissionsTest.cpp
    unit/RubricTest.cpp unit/SimilarityTest.cpp unit/PairOrderTest.cpp unit/BatchHtmlTest.cpp
    unit/CheckUninitialisedTest.cpp unit/StudentToolsTest.cpp unit/StudentSideTest.cpp
    unit/BindingNotesTest.cpp
    LAYERS llum_check_private)
  llum_add_test(LectureTest unit/LectureTest.cpp unit/RatioIntervalTest.cpp unit/BenchTest.cpp
    unit/BenchSweepTest.cpp
    LAYERS llum_lecture)
  llum_add_test(GlslTest unit/GlslReadingTest.cpp unit/GlslInstrumentTest.cpp unit/GlslEsTest.cpp
    unit/LoopGuardTest.cpp LAYERS llum_glsl)

  # A context (llvmpipe in CI).
  llum_add_test(RendererGLTest gl/GlObjectsGLTest.cpp gl/GlRendererGLTest.cpp
    gl/UniformMaterialGLTest.cpp gl/ExactCullingGLTest.cpp gl/DeferredLightingGLTest.cpp gl/WorkCountersGLTest.cpp
    gl/RenderTargetGLTest.cpp gl/ImageBlitGLTest.cpp
    gl/GlTestUtil.cpp
    LAYERS llum_gl llum_io llum_scene llum_soft)
  llum_add_test(CrossCheckGLTest gl/CrossCheckGLTest.cpp gl/GlTestUtil.cpp
    LAYERS llum_gl llum_io llum_scene llum_soft)
  # Every render runs in llum check's own child processes (no context in the test process).
  llum_add_test(CheckGLTest check/CheckGLTest.cpp check/CheckFixedLightGLTest.cpp
    check/CheckMistakesGLTest.cpp check/StudentCullingGLTest.cpp check/CheckWorkerGLTest.cpp
    LAYERS llum_check_private llum_gl llum_io)
  # llum-student --serve beside a context of the test's own, to compare their images.
  llum_add_test(CheckServerGLTest check/CheckServerGLTest.cpp LAYERS llum_check llum_gl)
  # llum check reading the program (its children make the contexts).
  llum_add_test(CheckProgramGLTest check/CheckProgramGLTest.cpp check/CheckProgramPairsGLTest.cpp
    check/CheckEachLightGLTest.cpp
    LAYERS llum_check)
  # The trace: the student's values at a pixel, checked against the drawn pixel bit for bit.
  llum_add_test(TraceGLTest check/TraceGLTest.cpp
    LAYERS llum_check llum_gl llum_io llum_glsl llum_soft)
  llum_add_test(CliGLTest cli/CliRenderGLTest.cpp cli/CliDriverGLTest.cpp cli/CliSoftTest.cpp
    cli/CliHostileBatchTest.cpp cli/CliMoodleBatchTest.cpp
    cli/CliCheckTest.cpp cli/CliSwappedPairTest.cpp cli/CliRun.cpp
    LAYERS llum_check_private llum_io nlohmann_json::nlohmann_json)
  llum_add_test(LectureGLTest cli/LectureGLTest.cpp cli/CliRun.cpp
    LAYERS llum_io llum_scene nlohmann_json::nlohmann_json)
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
    llum_test_target(${name} llum_io nlohmann_json::nlohmann_json)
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
        # the other tiers' tests), as the whole binary did: two windows at once would halve the
        # CPU each gets (the student's program's limits are CPU time, 2 s a frame, but a
        # script's waits and the hot-reload latency are the clock's).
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
