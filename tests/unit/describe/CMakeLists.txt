include(GoogleTest)

# Documents and descriptors of effects, materials, pipelines and scenes: linked against the description module
# alone (and the validate tool's GL-free checks), so these tests also prove it needs no GL (DESIGN.md).
add_executable(tessera_describe_tests
  document_test.cpp
  json_position_test.cpp
  effect_parser_test.cpp
  effect_files_test.cpp
  material_test.cpp
  variant_test.cpp
  yaml_patch_test.cpp
  yaml_edit_test.cpp
  inheritance_test.cpp
  axes_test.cpp
  scene_desc_test.cpp
  pipeline_desc_test.cpp
  enum_tables_test.cpp
  chain_test.cpp
  schema_test.cpp
  fuzz_regressions_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_descriptors.cpp
)
target_include_directories(tessera_describe_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_describe_tests PRIVATE tessera_describe tessera_validate_core GTest::gtest_main nlohmann_json::nlohmann_json tessera_warnings)
# The positive tests read data/ and shaders/ relative to the project root.
gtest_discover_tests(tessera_describe_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
