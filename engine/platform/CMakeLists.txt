# Headless backends (EGL, OSMesa). The GLFW window backend is a separate target so tools and the GPU bundle
# never need GLFW.
add_library(tessera_platform STATIC src/backend.cpp src/egl_context.cpp src/osmesa_context.cpp)
target_include_directories(tessera_platform PUBLIC include)
target_link_libraries(tessera_platform PUBLIC tessera_core PRIVATE tessera_glad_egl tessera_warnings)
if(TESSERA_WITH_OSMESA)
  target_compile_definitions(tessera_platform PRIVATE TESSERA_HAVE_OSMESA=1)
  target_link_libraries(tessera_platform PRIVATE PkgConfig::OSMESA)
else()
  target_compile_definitions(tessera_platform PRIVATE TESSERA_HAVE_OSMESA=0)
endif()

if(TESSERA_WITH_WINDOW)
  add_library(tessera_platform_window STATIC src/window_context.cpp)
  target_include_directories(tessera_platform_window PUBLIC include)
  target_link_libraries(tessera_platform_window PUBLIC tessera_platform PRIVATE glfw tessera_warnings)
endif()
