# The generators are a library so unit tests can check their output (determinism, coastline) directly.
add_library(tessera_gen_assets_lib STATIC
  src/noise.cpp
  src/terrain_textures.cpp
  src/material_textures.cpp
  src/pastry.cpp
  src/model_writers.cpp
  src/animation_assets.cpp
  src/lantern.cpp
  src/material_grids.cpp
  src/generate.cpp
  src/environment_hdr.cpp
)
target_include_directories(tessera_gen_assets_lib PUBLIC include)
target_link_libraries(tessera_gen_assets_lib PUBLIC tessera_asset PRIVATE tessera_geometry nlohmann_json::nlohmann_json tessera_warnings)

add_executable(tessera_gen_assets src/main.cpp)
target_link_libraries(tessera_gen_assets PRIVATE tessera_gen_assets_lib tessera_warnings)
