add_library(tessera_geometry STATIC src/procedural.cpp src/gerstner.cpp)
target_include_directories(tessera_geometry PUBLIC include)
target_link_libraries(tessera_geometry PUBLIC tessera_core tessera_asset tessera_describe glm::glm PRIVATE tessera_warnings)
