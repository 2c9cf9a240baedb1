include(GoogleTest)

# The GL state tracker against a fake GL that reuses deleted names (as NVIDIA does): no context.
add_executable(tessera_gl_unit_tests
  state_tracker_test.cpp
)
target_link_libraries(tessera_gl_unit_tests PRIVATE tessera_gl GTest::gtest_main tessera_warnings)
gtest_discover_tests(tessera_gl_unit_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
