find_package(ZLIB REQUIRED)
find_package(meshoptimizer REQUIRED)  # libmeshoptimizer-dev: levels of detail (mesh_lod.cpp)

add_library(tessera_asset STATIC
  src/asset_roots.cpp
  src/image_data.cpp
  src/image_filter.cpp
  src/png_encode.cpp
  src/hdr_image.cpp
  src/mesh_data.cpp
  src/mesh_lod.cpp
  src/mesh_tangents.cpp
  src/model_import.cpp
  src/model_data.cpp
  src/gltf_animation.cpp
  src/gltf_document.cpp
  src/gltf_extensions.cpp
  src/gltf_instances.cpp
  src/gltf_materials.cpp
  src/gltf_normalize.cpp
  src/model_deform.cpp
  src/model_validate.cpp
  src/gltf_preflight.cpp
  src/gltf_structure.cpp
  src/json_locate.cpp
  src/obj_preflight.cpp
  src/file_watcher.cpp
)
target_include_directories(tessera_asset PUBLIC include PRIVATE src)
target_link_libraries(tessera_asset
  PUBLIC tessera_core glm::glm
  PRIVATE assimp::assimp meshoptimizer::meshoptimizer PkgConfig::STB PkgConfig::WEBP ZLIB::ZLIB nlohmann_json::nlohmann_json tessera_warnings)
