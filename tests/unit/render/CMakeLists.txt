include(GoogleTest)

# The render layer's pure CPU rules, no GL context: shadow layout (2D/cube choice, re-layout, cascade splits,
# the shadow budget), sort keys and the radix sort, the view frustum.
add_executable(tessera_render_unit_tests
  shadow_layout_test.cpp
  sort_key_test.cpp
)
target_link_libraries(tessera_render_unit_tests PRIVATE tessera_render GTest::gtest_main tessera_warnings)
gtest_discover_tests(tessera_render_unit_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
