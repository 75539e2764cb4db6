# glslang for the page (llum_glsl, the reading of `llum check`): Debian's glslang source
# package built with emscripten by scripts/web.sh into a cache outside the clone
# (LLUM_GLSLANG_WASM: lib/ with the static libraries, include/glslang with the source's
# headers, VERSION). The build itself downloads nothing: without that folder it stops here.
set(LLUM_GLSLANG_WASM "" CACHE PATH
  "glslang built with emscripten (scripts/web.sh makes it: ~/.cache/llum/glslang-wasm-VERSION)")
if(NOT LLUM_GLSLANG_WASM OR NOT EXISTS ${LLUM_GLSLANG_WASM}/VERSION)
  message(FATAL_ERROR "LLUM_GLSLANG_WASM (\"${LLUM_GLSLANG_WASM}\") is not a glslang built with "
    "emscripten: scripts/web.sh builds one from Debian's source package and passes it")
endif()
file(READ ${LLUM_GLSLANG_WASM}/VERSION LLUM_GLSLANG_WASM_VERSION)
string(STRIP "${LLUM_GLSLANG_WASM_VERSION}" LLUM_GLSLANG_WASM_VERSION)
message(STATUS "glslang for the page: ${LLUM_GLSLANG_WASM_VERSION} (${LLUM_GLSLANG_WASM})")

# The native package's target names (src/glsl/CMakeLists.txt links these), over the archives.
function(llum_glslang_archive target file)
  add_library(${target} STATIC IMPORTED)
  set_target_properties(${target} PROPERTIES
    IMPORTED_LOCATION ${LLUM_GLSLANG_WASM}/lib/${file}
    INTERFACE_INCLUDE_DIRECTORIES ${LLUM_GLSLANG_WASM}/include)
endfunction()
llum_glslang_archive(glslang::MachineIndependent libMachineIndependent.a)
llum_glslang_archive(glslang::GenericCodeGen libGenericCodeGen.a)
llum_glslang_archive(glslang::OSDependent libOSDependent.a)
llum_glslang_archive(glslang::OGLCompiler libOGLCompiler.a)
llum_glslang_archive(glslang::glslang libglslang.a)
llum_glslang_archive(glslang::glslang-default-resource-limits
  libglslang-default-resource-limits.a)
set_property(TARGET glslang::glslang PROPERTY INTERFACE_LINK_LIBRARIES
  glslang::MachineIndependent glslang::GenericCodeGen glslang::OSDependent glslang::OGLCompiler)
set_property(TARGET glslang::MachineIndependent PROPERTY INTERFACE_LINK_LIBRARIES
  glslang::GenericCodeGen glslang::OSDependent glslang::OGLCompiler)
