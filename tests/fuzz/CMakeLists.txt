# libFuzzer targets (configure with clang and -DTESSERA_FUZZ=ON; scripts/fuzz.sh does): one per parser.
foreach(target descriptors glsl models)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
target_link_libraries(fuzz_descriptors PRIVATE tessera_describe tessera_warnings)
target_link_libraries(fuzz_glsl PRIVATE tessera_effect tessera_warnings)
target_link_libraries(fuzz_models PRIVATE tessera_asset tessera_warnings)
