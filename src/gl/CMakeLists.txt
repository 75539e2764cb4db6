# llum_gl: OpenGL 3.3 core. The EGL (or window) context, RAII objects, programs, render
# targets, GlRenderer, and the viewer's overlays. The GLSL sources are real files in shaders/,
# embedded into the library at build time.
set(LLUM_SHADER_FILES
  ${PROJECT_SOURCE_DIR}/shaders/lighting.glsl
  ${PROJECT_SOURCE_DIR}/shaders/llum.vert
  ${PROJECT_SOURCE_DIR}/shaders/llum.frag
  ${PROJECT_SOURCE_DIR}/shaders/deferred.vert
  ${PROJECT_SOURCE_DIR}/shaders/deferred.frag
  ${PROJECT_SOURCE_DIR}/shaders/overlay.vert
  ${PROJECT_SOURCE_DIR}/shaders/overlay.frag
  ${PROJECT_SOURCE_DIR}/shaders/normals.vert
  ${PROJECT_SOURCE_DIR}/shaders/normals.geom
  ${PROJECT_SOURCE_DIR}/shaders/check/check_lighting.glsl
  ${PROJECT_SOURCE_DIR}/shaders/check/check.vert
  ${PROJECT_SOURCE_DIR}/shaders/check/check.frag
)
string(REPLACE ";" "|" LLUM_SHADER_LIST "${LLUM_SHADER_FILES}")
set(LLUM_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp) # the sources; ShaderSources.cpp looks them up
add_custom_command(OUTPUT ${LLUM_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${LLUM_SHADER_CPP} "-DFILES=${LLUM_SHADER_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${LLUM_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

if(EMSCRIPTEN)
  # The page's llum_gl (cmake/Web.cmake): GlRenderer on the WebGL2 context the page makes
  # (GlApi.h: OpenGL ES 3.0's header, GLSL ES 3.00 preludes), no EGL (ContextWeb.cpp), and
  # none of the viewer's overlays (geometry shaders and glPolygonMode, which WebGL2 lacks).
  llum_add_layer(llum_gl
    ContextWeb.cpp
    Program.cpp
    RenderTarget.cpp
    GlRenderer.cpp
    ExactCulling.cpp
    DeferredLighting.cpp
    ShaderSources.cpp
    LightingCounter.cpp
    ${LLUM_SHADER_CPP}
  )
  target_link_libraries(llum_gl PUBLIC llum_core)
  return()
endif()

llum_add_layer(llum_gl
  Context.cpp
  Program.cpp
  RenderTarget.cpp
  GlRenderer.cpp
  ExactCulling.cpp
  DeferredLighting.cpp
  GlViewLayer.cpp
  ImageBlit.cpp
  ShaderSources.cpp
  Overlays.cpp
  LightingCounter.cpp
  ${LLUM_SHADER_CPP}
)
# Public: libepoxy, which llum/gl/GlApi.h (under the RAII objects and Program) includes.
target_link_libraries(llum_gl PUBLIC llum_core PkgConfig::EPOXY PRIVATE OpenGL::EGL)
