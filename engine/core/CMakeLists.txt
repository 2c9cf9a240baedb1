add_library(tessera_core STATIC src/diagnostic.cpp src/assert.cpp src/log.cpp src/text.cpp)
target_include_directories(tessera_core PUBLIC include)
target_link_libraries(tessera_core PUBLIC tessera_warnings)
