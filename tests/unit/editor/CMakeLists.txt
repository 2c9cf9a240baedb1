include(GoogleTest)

# The editor's model: undo history and scene saving, no GL context.
add_executable(tessera_editor_tests
  edit_history_test.cpp
  scene_save_test.cpp
  autosave_test.cpp
  pipeline_save_test.cpp
  view_camera_test.cpp
)
target_link_libraries(tessera_editor_tests PRIVATE tessera_editor GTest::gtest_main tessera_warnings)
gtest_discover_tests(tessera_editor_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
