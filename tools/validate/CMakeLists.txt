# The checks behind the tool, as a library the unit tests link (tests/unit/describe/schema_test.cpp); it needs no GL.
add_library(tessera_validate_core STATIC validation.cpp)
target_include_directories(tessera_validate_core PUBLIC .)
target_link_libraries(tessera_validate_core PUBLIC tessera_describe tessera_asset nlohmann_json::nlohmann_json PRIVATE tessera_warnings)

add_executable(tool_validate main.cpp)
target_link_libraries(tool_validate PRIVATE tessera_validate_core tessera_tool_common nlohmann_json::nlohmann_json tessera_warnings)
set_target_properties(tool_validate PROPERTIES OUTPUT_NAME validate)
