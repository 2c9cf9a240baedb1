include(GoogleTest)

add_executable(tessera_asset_tests
  image_data_test.cpp
  hdr_image_test.cpp
  model_import_test.cpp
  hostile_model_test.cpp
  gltf_import_test.cpp
  asset_roots_test.cpp
  gen_assets_test.cpp
  file_watcher_test.cpp
  mesh_lod_test.cpp
  animation_test.cpp
  fuzz_corpus_test.cpp
  json_locate_test.cpp
)
# json_locate_test.cpp tests an internal header of the importer.
target_include_directories(tessera_asset_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/common ${PROJECT_SOURCE_DIR}/engine/asset/src)
target_link_libraries(tessera_asset_tests PRIVATE tessera_asset tessera_gen_assets_lib GTest::gtest_main PkgConfig::STB PkgConfig::WEBP nlohmann_json::nlohmann_json tessera_warnings)
# Tests read data/ relative to the project root.
gtest_discover_tests(tessera_asset_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
