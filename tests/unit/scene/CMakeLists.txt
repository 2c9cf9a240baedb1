include(GoogleTest)

# Scene and pipeline descriptors and procedural meshes: pure CPU, no GL context.
add_executable(tessera_scene_tests
  scene_desc_test.cpp
  pipeline_desc_test.cpp
  procedural_test.cpp
  gerstner_test.cpp
  enum_tables_test.cpp
)
# Shares the small document helpers of the effect tests.
target_include_directories(tessera_scene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../effect)
target_link_libraries(tessera_scene_tests PRIVATE tessera_effect tessera_scene tessera_render GTest::gtest_main nlohmann_json::nlohmann_json tessera_warnings)
gtest_discover_tests(tessera_scene_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
