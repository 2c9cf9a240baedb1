add_library(tessera_gl_fixture STATIC gl_fixture.cpp)
target_include_directories(tessera_gl_fixture PUBLIC .)
target_link_libraries(tessera_gl_fixture PUBLIC tessera_tool_common GTest::gtest PRIVATE tessera_warnings)

add_executable(tessera_gl_tests foundation_test.cpp temple_test.cpp shadow_test.cpp shadow_exact_test.cpp terrain_test.cpp post_test.cpp
  hot_reload_test.cpp descriptor_tests_test.cpp pbr_test.cpp environment_test.cpp tonemap_test.cpp pbr_features_test.cpp gltf_test.cpp hostile_input_test.cpp
  render_world_test.cpp light_clusters_test.cpp antialiasing_test.cpp scene_editor_test.cpp picking_test.cpp gizmo_test.cpp debug_views_test.cpp quit_prompt_test.cpp quality_test.cpp ambient_occlusion_test.cpp deferred_test.cpp renderer_lifetime_test.cpp skinning_test.cpp timeline_test.cpp animation_pointer_test.cpp morph_attributes_test.cpp material_panel_test.cpp tangent_test.cpp node_extensions_test.cpp transmission_test.cpp primitive_modes_test.cpp temporal_aa_test.cpp)
target_include_directories(tessera_gl_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_link_libraries(tessera_gl_tests PRIVATE tessera_gl_fixture GTest::gtest_main nlohmann_json::nlohmann_json tessera_warnings)
# descriptor_tests_test.cpp runs tools/validate --json end to end.
add_dependencies(tessera_gl_tests tool_validate tool_render)
target_compile_definitions(tessera_gl_tests PRIVATE TESSERA_VALIDATE_BINARY="$<TARGET_FILE:tool_validate>" TESSERA_RENDER_BINARY="$<TARGET_FILE:tool_render>")
# The inspector's save path is tested end to end where the UI module is built (not in the GPU bundle).
if(TARGET tessera_ui)
  target_link_libraries(tessera_gl_tests PRIVATE tessera_ui)
  target_compile_definitions(tessera_gl_tests PRIVATE TESSERA_HAVE_UI=1)
endif()

# The same GL tests run twice: on OSMesa (as the design asks) and on EGL (OSMesa is gone from Mesa 25.1 on).
set(TESSERA_GL_BACKENDS egl)
if(TESSERA_WITH_OSMESA)
  list(PREPEND TESSERA_GL_BACKENDS osmesa)
endif()
# The sanitizer build runs the slowest scenes (the whole temple, each for minutes under ASan) on EGL only:
# TESSERA_OSMESA_TEST_FILTER is a gtest filter for the OSMesa run (scripts/test.sh sets it there).
set(TESSERA_OSMESA_TEST_FILTER "" CACHE STRING "gtest filter for the OSMesa run of the GL tests (empty: all)")
foreach(backend IN LISTS TESSERA_GL_BACKENDS)
  set(filter "*")
  if(backend STREQUAL "osmesa" AND TESSERA_OSMESA_TEST_FILTER)
    set(filter "${TESSERA_OSMESA_TEST_FILTER}")
  endif()
  gtest_discover_tests(tessera_gl_tests
    TEST_PREFIX "${backend}."
    TEST_FILTER "${filter}"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES ENVIRONMENT "TESSERA_BACKEND=${backend};LP_NUM_THREADS=2"
    DISCOVERY_TIMEOUT 60)
endforeach()

# The explicit command that rewrites golden references (then look at every changed PNG before committing):
#   cmake --build build --target update-goldens
add_custom_target(update-goldens
  COMMAND ${CMAKE_COMMAND} -E env TESSERA_UPDATE_GOLDENS=1 TESSERA_BACKEND=osmesa $<TARGET_FILE:tessera_gl_tests> --gtest_filter=*MatchesGolden*:*MatchGoldens*
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS tessera_gl_tests
  COMMENT "Rewriting tests/golden/*.png from the current renderer")
