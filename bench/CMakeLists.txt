# Benchmarks: every folder with a CMakeLists.txt (bench/<area>/) is added.
file(GLOB _bench_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "*")
list(SORT _bench_dirs)
foreach(_d IN LISTS _bench_dirs)
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${_d}"
     AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_d}/CMakeLists.txt")
    add_subdirectory(${_d})
  endif()
endforeach()
