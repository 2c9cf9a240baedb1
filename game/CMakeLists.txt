# The game: a window, the editor's view camera (engine/editor view_camera.hpp), the inspectors and the hot-reload loop. No GL calls and no GLFW here:
# those live in engine/ (render, ui, platform).
add_executable(tessera main.cpp options.cpp panels.cpp app.cpp)
target_link_libraries(tessera PRIVATE tessera_ui tessera_render tessera_platform_window tessera_warnings)
set_target_properties(tessera PROPERTIES OUTPUT_NAME tessera)
