# Code that many plugins share (mesh adjacency, spatial search, ...) lives in common/ and is
# linked statically into each plugin that needs it.
add_subdirectory(common)

# Every other folder with a CMakeLists.txt is one plugin (one .so, one or more stages).
file(GLOB _plugin_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "*")
list(SORT _plugin_dirs)
foreach(_d IN LISTS _plugin_dirs)
  if(NOT _d STREQUAL "common" AND IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${_d}"
     AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_d}/CMakeLists.txt")
    add_subdirectory(${_d})
  endif()
endforeach()
