# llum_lab: the lab's interaction model for both front ends, the viewer and the page (camera
# moves, dragging a light, the split view's labels, heat map and composite, the validated scene
# edits), no OpenGL: its tests need no context.
llum_add_layer(llum_lab
  CameraMoves.cpp
  SplitViews.cpp
  SceneEdits.cpp
  InspectedPoint.cpp
  Session.cpp
  Script.cpp
  Input.cpp
  TraceView.cpp
  PictureClicks.cpp
  Controls.cpp
  WindowText.cpp
  VectorLabels.cpp
  SceneSync.cpp
)
target_link_libraries(llum_lab PUBLIC llum_core llum_soft PRIVATE llum_scene nlohmann_json::nlohmann_json)
