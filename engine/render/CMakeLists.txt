add_library(tessera_render STATIC src/gpu_mesh.cpp src/render_targets.cpp src/renderer.cpp
  src/render_scene.cpp src/render_scene_models.cpp src/render_scene_deform.cpp src/render_scene_edit.cpp
  src/frame_renderer.cpp src/frame_pick.cpp src/scene_pass.cpp src/post_pass.cpp src/shadow_maps.cpp src/shadow_layout.cpp src/engine_textures.cpp src/method_choice.cpp
  src/hot_reload.cpp src/present.cpp src/gpu_timers.cpp src/environment.cpp src/render_world.cpp src/scene_drawer.cpp src/light_clusters.cpp)
target_include_directories(tessera_render PUBLIC include)
target_link_libraries(tessera_render PUBLIC tessera_core tessera_gl tessera_describe tessera_effect tessera_geometry PRIVATE tessera_warnings)
