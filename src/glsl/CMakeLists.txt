# llum_glsl: a student's shader read as data (glslang; no OpenGL): variables, functions,
# statements with their source ranges, the data flow, and the instrumented copies the trace
# runs (docs/trace.md); and, as text alone, the course's GLSL as GLSL ES 3.00 for WebGL2 and the
# page's cap on its loops (GlslEs, LoopGuard: docs/web.md).
llum_add_layer(llum_glsl
  Lexer.cpp
  Reader.cpp
  Instrument.cpp
  GlslEs.cpp
  LoopGuard.cpp
)
target_link_libraries(llum_glsl PRIVATE glslang::glslang glslang::glslang-default-resource-limits
  glslang::OGLCompiler Threads::Threads)
# Debian's glslang is built without RTTI: UBSan's vptr check would need its typeinfo.
target_compile_options(llum_glsl PRIVATE -fno-sanitize=vptr)
