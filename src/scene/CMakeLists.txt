# llum_scene: the scene file (SPEC §3): parser, writer, and building a scene's objects from
# primitives and model files (above io: core reads no files).
llum_add_layer(llum_scene
  SceneLoader.cpp
  ViewChoice.cpp
  SceneParser.cpp
  SceneWriter.cpp
  JsonLocator.cpp
)
target_link_libraries(llum_scene PUBLIC llum_core PRIVATE llum_io nlohmann_json::nlohmann_json)
