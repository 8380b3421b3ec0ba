# hanimkit-io: PLY / OBJ / CAESAR .lnd / landmark table readers and writers.
find_package(ZLIB REQUIRED)

# The format core, shared by the plugin, the unit tests, the benchmark and the fuzzers.
set(HK_IO_CORE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/hk_io_util.c
  ${CMAKE_CURRENT_SOURCE_DIR}/hk_ply.c
  ${CMAKE_CURRENT_SOURCE_DIR}/hk_obj.c
  ${CMAKE_CURRENT_SOURCE_DIR}/hk_lnd.c)
add_library(hk_io_core STATIC ${HK_IO_CORE_SOURCES})
target_include_directories(hk_io_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_io_core PUBLIC hanimkit::sdk hk_common ZLIB::ZLIB m)
set_target_properties(hk_io_core PROPERTIES C_VISIBILITY_PRESET hidden)

hanimkit_add_plugin(hanimkit-io SOURCES hk_io_plugin.c LIBRARIES hk_io_core)

if(HANIMKIT_FUZZ)
  add_subdirectory(fuzz)
endif()
