# llum_add_layer(NAME SOURCES...): one static library of a layer, llum_<layer> (src/<layer>/),
# with its warnings and its two tiers of headers (docs/architecture.md, "Headers"):
#
# - public: include/llum/<layer>/, and only that folder. Each layer's include root is a folder
#   of its own in the build tree, ${PROJECT_BINARY_DIR}/layers/<layer>/, holding one link,
#   llum/<layer> -> include/llum/<layer>. A target sees llum/<layer>/ for exactly the layers it
#   links (directly, or through a layer's PUBLIC links), so including a header of a layer it
#   does not link is a compile error ("llum/gl/Program.h: No such file"), and the build
#   enforces the layering that each CMakeLists declares beside its call.
# - private: src/<layer>/, the layer's own sources' include path. Its tests and fuzzers, and
#   nothing else, link llum_<layer>_private, whose root ${PROJECT_BINARY_DIR}/layers/private/
#   <layer>/ holds one link, <layer> -> src/<layer>: they include "check/CheckInternal.h",
#   never another layer's private headers (scripts/dev/check-layers.py checks who links it).
#
# An installed llum has every public folder under one include/llum/ (the umbrella).
function(llum_layer_root link target)
  get_filename_component(parent ${link} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(IS_SYMLINK ${link} OR EXISTS ${link})
    file(REMOVE ${link})
  endif()
  file(CREATE_LINK ${target} ${link} SYMBOLIC)
endfunction()

function(llum_add_layer name)
  string(REGEX REPLACE "^llum_" "" layer ${name})
  set(public ${PROJECT_SOURCE_DIR}/include/llum/${layer})
  set(private ${PROJECT_SOURCE_DIR}/src/${layer})
  if(NOT IS_DIRECTORY ${public} OR NOT IS_DIRECTORY ${private})
    message(FATAL_ERROR "${name}: a layer has include/llum/${layer}/ and src/${layer}/")
  endif()
  set(root ${PROJECT_BINARY_DIR}/layers/${layer})
  set(private_root ${PROJECT_BINARY_DIR}/layers/private/${layer})
  llum_layer_root(${root}/llum/${layer} ${public})
  llum_layer_root(${private_root}/${layer} ${private})

  add_library(${name} STATIC ${ARGN})
  add_library(llum::${name} ALIAS ${name})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${root}>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${private})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  install(TARGETS ${name} EXPORT llumTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

  # The private tier, for the layer's own tests and fuzzers (never installed).
  add_library(${name}_private INTERFACE)
  target_include_directories(${name}_private INTERFACE ${private_root})
  target_link_libraries(${name}_private INTERFACE ${name})
endfunction()
