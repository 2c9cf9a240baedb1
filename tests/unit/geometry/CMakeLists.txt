include(GoogleTest)

# Procedural meshes and Gerstner waves: pure CPU, no GL context.
add_executable(tessera_geometry_tests
  procedural_test.cpp
  gerstner_test.cpp
)
target_link_libraries(tessera_geometry_tests PRIVATE tessera_geometry GTest::gtest_main tessera_warnings)
gtest_discover_tests(tessera_geometry_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
