add_library(tessera_scene STATIC src/procedural.cpp src/gerstner.cpp)
target_include_directories(tessera_scene PUBLIC include)
target_link_libraries(tessera_scene PUBLIC tessera_core tessera_asset tessera_describe glm::glm PRIVATE tessera_warnings)
