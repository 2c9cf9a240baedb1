# Dear ImGui glue and inspectors generated from descriptor metadata. Debian's libimgui-dev ships the GLFW and
# OpenGL 3 backends inside libimgui.a; the GLFW backend needs glfw at link time, but no header here
# includes GLFW (imgui_impl_glfw.h only forward-declares GLFWwindow).
add_library(tessera_ui STATIC
  src/imgui_layer.cpp
  src/parameter_inspector.cpp
  src/material_edits.cpp
  src/light_editor.cpp
  src/frame_stats.cpp
  src/reload_view.cpp
  src/scene_editor_view.cpp
  src/toasts.cpp
  src/quit_prompt.cpp
  src/timeline.cpp
  src/gizmo.cpp)
target_include_directories(tessera_ui PUBLIC include)
target_link_libraries(tessera_ui PUBLIC tessera_core tessera_effect tessera_geometry tessera_render tessera_editor tessera_editor_scene PkgConfig::IMGUI
  PRIVATE glfw ${CMAKE_DL_LIBS} tessera_warnings)
