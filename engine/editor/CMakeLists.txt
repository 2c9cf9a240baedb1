# The editor's model, without GL or ImGui: the undo history and saving scene edits into their files. The UI
# (engine/ui) and the game drive it; its tests run everywhere, the sanitizer build included.
add_library(tessera_editor STATIC
  src/edit_history.cpp
  src/scene_save.cpp
  src/autosave.cpp
  src/pipeline_save.cpp
  src/view_camera.cpp)
target_include_directories(tessera_editor PUBLIC include)
target_link_libraries(tessera_editor PUBLIC tessera_core tessera_describe PRIVATE tessera_warnings)

# The scene editing model on a live renderer (still no ImGui): selection, edits through the renderer's edit API as
# undo steps, the hot reload's reconciliation, autosave and saving. engine/ui draws it.
add_library(tessera_editor_scene STATIC src/scene_editing.cpp)
target_link_libraries(tessera_editor_scene PUBLIC tessera_editor tessera_render PRIVATE tessera_warnings)
