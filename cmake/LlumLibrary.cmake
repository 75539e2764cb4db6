# llum_add_layer(NAME SOURCES...): one static library of a layer (src/<layer>/), with the
# project's public headers (include/llum/) and its warnings. Dependencies are declared
# beside each call, so the build itself enforces the layering of docs/architecture.md.
function(llum_add_layer name)
  add_library(${name} STATIC ${ARGN})
  add_library(llum::${name} ALIAS ${name})
  target_include_directories(${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  install(TARGETS ${name} EXPORT llumTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()
