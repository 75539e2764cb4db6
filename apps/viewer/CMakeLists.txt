# The interactive viewer (GLFW + Dear ImGui), a library that `llum view` calls into.
# Debian's libimgui-dev has the glfw and opengl3 backends compiled into libimgui.a.
add_library(llum_viewer STATIC
  Viewer.cpp
  ViewRenderer.cpp
  Panel.cpp
  Vectors.cpp
  YoursSide.cpp
)
target_include_directories(llum_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(llum_viewer
  PUBLIC llum::llum
  PRIVATE glfw PkgConfig::IMGUI nlohmann_json::nlohmann_json PkgConfig::EPOXY ${CMAKE_DL_LIBS})
target_compile_options(llum_viewer PRIVATE -Wall -Wextra)
