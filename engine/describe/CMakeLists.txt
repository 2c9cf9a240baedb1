# Descriptions: documents with positions, schemas and migrations, the YAML patcher, and the descriptors of
# effects, materials, pipelines and scenes with their defaults and pure validation. No GL (DESIGN.md).
add_library(tessera_describe STATIC
  src/document.cpp src/document_yaml.cpp src/document_json.cpp src/document_resolve.cpp src/schema_reader.cpp
  src/json_schema.cpp src/yaml_patch.cpp src/yaml_edit.cpp
  src/effect_desc.cpp src/effect_parser.cpp src/effect_sections.cpp src/material_desc.cpp
  src/pipeline_desc.cpp src/scene_desc.cpp)
target_include_directories(tessera_describe PUBLIC include)
target_link_libraries(tessera_describe PUBLIC tessera_core tessera_asset glm::glm
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json tessera_warnings)
