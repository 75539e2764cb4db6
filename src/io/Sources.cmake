# llum_io's sources that need neither Assimp nor a child process: the native llum_io and the
# page's (both in CMakeLists.txt here) build them from this list.
set(LLUM_IO_PORTABLE_SOURCES
  AtomicFile.cpp
  Png.cpp
  ModelImport.cpp
  DeclaredCounts.cpp
  ObjReader.cpp
  ReaderSupport.cpp
  PlyReader.cpp
  OffReader.cpp
  StlReader.cpp
)
list(TRANSFORM LLUM_IO_PORTABLE_SOURCES PREPEND ${CMAKE_CURRENT_LIST_DIR}/)
