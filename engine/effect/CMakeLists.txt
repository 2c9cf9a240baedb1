add_library(tessera_effect STATIC
  src/glsl_preprocessor.cpp src/program.cpp src/effect.cpp src/texture_cache.cpp src/material.cpp src/material_layout.cpp
  src/library.cpp
  src/model_material.cpp src/program_cache.cpp)
target_include_directories(tessera_effect PUBLIC include)
target_link_libraries(tessera_effect PUBLIC tessera_core tessera_gl tessera_asset tessera_describe
  PRIVATE nlohmann_json::nlohmann_json tessera_warnings)
