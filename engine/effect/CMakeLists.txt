add_library(tessera_effect STATIC
  src/document.cpp src/document_yaml.cpp src/document_json.cpp src/schema_reader.cpp
  src/effect_desc.cpp src/effect_parser.cpp src/glsl_preprocessor.cpp src/program.cpp
  src/effect.cpp src/texture_cache.cpp src/material.cpp src/material_layout.cpp src/library.cpp
  src/yaml_patch.cpp
  src/document_resolve.cpp src/effect_sections.cpp src/json_schema.cpp src/program_cache.cpp)
target_include_directories(tessera_effect PUBLIC include)
target_link_libraries(tessera_effect PUBLIC tessera_core tessera_gl tessera_asset
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json tessera_warnings)
