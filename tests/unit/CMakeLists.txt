add_subdirectory(asset)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/effect/CMakeLists.txt)
  add_subdirectory(effect)
endif()
