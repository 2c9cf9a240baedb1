include(GoogleTest)

# The GLSL preprocessor and the program cache's files: pure CPU, no GL context.
add_executable(tessera_effect_tests
  glsl_preprocessor_test.cpp
  program_cache_test.cpp
  fuzz_regressions_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/fuzz/fuzz_glsl.cpp
)
target_include_directories(tessera_effect_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../describe)
target_link_libraries(tessera_effect_tests PRIVATE tessera_effect tessera_geometry tessera_render GTest::gtest_main tessera_warnings)
# The positive tests read data/ and shaders/ relative to the project root.
gtest_discover_tests(tessera_effect_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
