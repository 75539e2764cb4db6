# llum_core: no OpenGL, no files. Mesh, normals, primitives, vertex cache, camera, the
# scene's types, lighting (C++), images, their comparison and text drawn into them.
llum_add_layer(llum_core
  Assert.cpp
  Mesh.cpp
  Normals.cpp
  Orientation.cpp
  SurfaceFacts.cpp
  Primitives.cpp
  Teapot.cpp
  Camera.cpp
  Scene.cpp
  Names.cpp
  Messages.cpp
  HeapTuning.cpp
  Lighting.cpp
  Image.cpp
  ImageCompare.cpp
  VertexCache.cpp
  BitmapFont.cpp
  Composite.cpp
)
target_link_libraries(llum_core PUBLIC glm::glm PRIVATE PkgConfig::STB Threads::Threads)
