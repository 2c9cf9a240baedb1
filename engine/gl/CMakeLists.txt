add_library(tessera_gl STATIC src/loader.cpp src/objects.cpp src/debug_output.cpp src/render_state.cpp src/program_interface.cpp)
target_include_directories(tessera_gl PUBLIC include)
target_link_libraries(tessera_gl PUBLIC tessera_core tessera_glad PRIVATE tessera_warnings)
