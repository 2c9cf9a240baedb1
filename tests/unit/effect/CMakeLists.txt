include(GoogleTest)

# Descriptor parsers, variants and the GLSL preprocessor: pure CPU, no GL context (STYLE.md "Tests").
add_executable(tessera_effect_tests
  document_test.cpp
  json_position_test.cpp
  effect_parser_test.cpp
  effect_files_test.cpp
  material_test.cpp
  variant_test.cpp
  glsl_preprocessor_test.cpp
  yaml_patch_test.cpp
  inheritance_test.cpp
  schema_test.cpp
  axes_test.cpp
  program_cache_test.cpp
)
target_include_directories(tessera_effect_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tessera_effect_tests PRIVATE tessera_effect tessera_scene tessera_render tessera_validate_core GTest::gtest_main tessera_warnings)
# The positive tests read data/ and shaders/ relative to the project root.
gtest_discover_tests(tessera_effect_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
