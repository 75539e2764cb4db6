# The GLSL sources are real files in shaders/; they are embedded into the library at build time.
set(LLUM_SHADER_FILES
  ${PROJECT_SOURCE_DIR}/shaders/lighting.glsl
  ${PROJECT_SOURCE_DIR}/shaders/llum.vert
  ${PROJECT_SOURCE_DIR}/shaders/llum.frag
  ${PROJECT_SOURCE_DIR}/shaders/overlay.vert
  ${PROJECT_SOURCE_DIR}/shaders/overlay.frag
  ${PROJECT_SOURCE_DIR}/shaders/normals.vert
  ${PROJECT_SOURCE_DIR}/shaders/normals.geom
  ${PROJECT_SOURCE_DIR}/shaders/check/check_lighting.glsl
  ${PROJECT_SOURCE_DIR}/shaders/check/check.vert
  ${PROJECT_SOURCE_DIR}/shaders/check/check.frag
)
string(REPLACE ";" "|" LLUM_SHADER_LIST "${LLUM_SHADER_FILES}")
set(LLUM_SHADER_CPP ${CMAKE_CURRENT_BINARY_DIR}/ShaderSources.cpp)
add_custom_command(OUTPUT ${LLUM_SHADER_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${LLUM_SHADER_CPP} "-DFILES=${LLUM_SHADER_LIST}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${LLUM_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding shaders" VERBATIM)

add_library(llum
  core/Mesh.cpp
  core/Normals.cpp
  core/Primitives.cpp
  core/Teapot.cpp
  core/Camera.cpp
  core/Scene.cpp
  core/SceneParser.cpp
  core/SceneWriter.cpp
  core/JsonLocator.cpp
  core/Lighting.cpp
  core/Image.cpp
  core/ImageCompare.cpp
  core/VertexCache.cpp
  io/AtomicFile.cpp
  io/Png.cpp
  io/ModelImport.cpp
  io/DeclaredCounts.cpp
  io/ObjReader.cpp
  io/AssimpReader.cpp
  io/ImportChild.cpp
  io/ObjExport.cpp
  gl/Context.cpp
  gl/Program.cpp
  gl/Framebuffer.cpp
  gl/GlRenderer.cpp
  soft/Pipeline.cpp
  soft/SoftRenderer.cpp
  soft/Explain.cpp
  gl/Overlays.cpp
  check/Interface.cpp
  check/Probes.cpp
  check/StudentRenderer.cpp
  check/Variants.cpp
  check/Children.cpp
  check/Diagnosis.cpp
  check/Fit.cpp
  check/Check.cpp
  check/Report.cpp
  check/Batch.cpp
  gl/ShaderSources.cpp
  ${LLUM_SHADER_CPP}
)
add_library(llum::llum ALIAS llum)
target_include_directories(llum
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/gl)
target_link_libraries(llum
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json assimp::assimp tinyobjloader::tinyobjloader
          OpenGL::EGL PkgConfig::EPOXY PkgConfig::STB Threads::Threads)
target_compile_options(llum PRIVATE -Wall -Wextra -Wpedantic)
set_target_properties(llum PROPERTIES POSITION_INDEPENDENT_CODE ON)

# llum-import: Assimp in a child process of its own (src/io/ImportChild.cpp says why). Built
# beside `llum`, installed in libexec; the library looks for it there (and LLUM_IMPORTER).
add_executable(llum_import io/ImporterMain.cpp)
set_target_properties(llum_import PROPERTIES OUTPUT_NAME llum-import
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(llum_import PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/io)
target_link_libraries(llum_import PRIVATE llum)
target_compile_options(llum_import PRIVATE -Wall -Wextra -Wpedantic)
set_source_files_properties(io/ImportChild.cpp PROPERTIES COMPILE_DEFINITIONS
  "LLUM_IMPORTER_BUILT=\"${PROJECT_BINARY_DIR}/llum-import\";LLUM_IMPORTER_INSTALLED=\"${CMAKE_INSTALL_FULL_LIBEXECDIR}/llum/llum-import\"")
install(TARGETS llum_import RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/llum)

install(TARGETS llum EXPORT llumTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/llum DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
