# llum_check: `llum check`, the student's shaders against the reference (SPEC §5). Its renders
# run in child processes of their own, on llum_gl's objects.
if(EMSCRIPTEN)
  # The page's llum_check (cmake/Web.cmake): the probes, the reading and the diagnosis as
  # natively, on the page's WebGL2 llum_gl and llum_glsl on glslang built with emscripten;
  # without what runs child processes, batches and archives (Children.cpp, CheckWorker.cpp,
  # StudentServer.cpp, Batch*.cpp, ...): PageJobs.cpp runs each job in the page instead.
  llum_add_layer(llum_check
    Interface.cpp
    UseMapping.cpp
    Probes.cpp
    StudentRenderer.cpp
    Variants.cpp
    Introspect.cpp
    Diagnosis.cpp
    Fit.cpp
    StudentProgram.cpp
    Check.cpp
    Report.cpp
    Trace.cpp
    ColourFacts.cpp
    EachLight.cpp
    Uninitialised.cpp
    TraceReport.cpp
    ProgramJudge.cpp
    ProgramConstants.cpp
    Hostile.cpp
    Rubric.cpp
    ReadProgram.cpp
    BindingNotes.cpp
    PageJobs.cpp
  )
  target_link_libraries(llum_check PUBLIC llum_core llum_scene llum_glsl
    PRIVATE llum_gl llum_soft llum_io nlohmann_json::nlohmann_json)
  # Its designated initialisers leave trailing fields to their defaults on purpose.
  target_compile_options(llum_check PRIVATE -Wno-missing-field-initializers)
  return()
endif()

llum_add_layer(llum_check
  Interface.cpp
  UseMapping.cpp
  Probes.cpp
  StudentRenderer.cpp
  Variants.cpp
  Children.cpp
  Introspect.cpp
  Diagnosis.cpp
  Fit.cpp
  StudentProgram.cpp
  PairOrder.cpp
  StudentServer.cpp
  StudentHelper.cpp
  StudentProgramPath.cpp
  CheckWorker.cpp
  Check.cpp
  Report.cpp
  Batch.cpp
  BatchHtml.cpp
  BatchTrace.cpp
  BatchWords.cpp
  Trace.cpp
  ColourFacts.cpp
  Uninitialised.cpp
  TraceReport.cpp
  ProgramJudge.cpp
  ReadProgram.cpp
  BindingNotes.cpp
  EachLight.cpp
  ProgramConstants.cpp
  Hostile.cpp
  Submissions.cpp
  Archive.cpp
  MoodleWorksheet.cpp
  Rubric.cpp
  Similarity.cpp
  BackgroundCheck.cpp
  StudentShaders.cpp
  StudentTools.cpp
  StudentSide.cpp
)
# Public: its headers name the scene's view choice (Check.h), the program read (Trace.h) and the
# lab's session the "yours" side works on (StudentSide.h), io's Subprocess (the children of
# BackgroundCheck.h and StudentTools.h).
# Private: gl's public objects (context, program, render target, culling, shader sources).
target_link_libraries(llum_check PUBLIC llum_core llum_scene llum_glsl llum_lab llum_io
  PRIVATE llum_gl llum_soft nlohmann_json::nlohmann_json Threads::Threads)
if(LIBARCHIVE_FOUND)
  target_compile_definitions(llum_check PRIVATE LLUM_HAS_LIBARCHIVE)
  target_link_libraries(llum_check PRIVATE PkgConfig::LIBARCHIVE)
endif()
set_source_files_properties(StudentProgramPath.cpp PROPERTIES COMPILE_DEFINITIONS
  "LLUM_STUDENT_BUILT=\"${PROJECT_BINARY_DIR}/llum-student\";LLUM_STUDENT_INSTALLED=\"${CMAKE_INSTALL_FULL_LIBEXECDIR}/llum/llum-student\"")

# llum-student: the student's program outside the probes runs in this program, started with
# posix_spawn (StudentMain.cpp). Built beside `llum`, installed in libexec; the library looks
# for it there (and LLUM_STUDENT), as for llum-import.
add_executable(llum_student StudentMain.cpp)
set_target_properties(llum_student PROPERTIES OUTPUT_NAME llum-student
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(llum_student PRIVATE llum_check llum_io) # llum_io: CheckWorker.h's Subprocess
target_compile_options(llum_student PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS llum_student RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/llum)
