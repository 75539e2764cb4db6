# llum_check: `llum check`, the student's shaders against the reference (SPEC §5). Its renders
# run in child processes of their own, on llum_gl's objects.
llum_add_layer(llum_check
  Interface.cpp
  UseMapping.cpp
  Probes.cpp
  StudentRenderer.cpp
  Variants.cpp
  Children.cpp
  Diagnosis.cpp
  Fit.cpp
  StudentProgram.cpp
  PairOrder.cpp
  StudentServer.cpp
  Check.cpp
  Report.cpp
  Batch.cpp
  Trace.cpp
  TraceReport.cpp
  ProgramJudge.cpp
  Hostile.cpp
)
target_include_directories(llum_check PRIVATE ${PROJECT_SOURCE_DIR}/src/gl)
target_link_libraries(llum_check PUBLIC llum_core
  PRIVATE llum_gl llum_glsl llum_soft llum_scene llum_io PkgConfig::EPOXY nlohmann_json::nlohmann_json Threads::Threads)
