# hanimkit-motion: read.bvh, write.bvh, motion.retarget. The core is a static library shared by
# the plugin, the tests in tests/motion and the libFuzzer target.
set(_hk_motion_tables "${CMAKE_CURRENT_BINARY_DIR}/hk_map_tables.c")
set(_hk_motion_data "${CMAKE_CURRENT_SOURCE_DIR}/data/cmu.tsv"
    "${CMAKE_CURRENT_SOURCE_DIR}/data/makehuman.tsv"
    "${CMAKE_CURRENT_SOURCE_DIR}/data/biovision.tsv"
    "${CMAKE_CURRENT_SOURCE_DIR}/data/mixamo.tsv")
add_custom_command(
  OUTPUT "${_hk_motion_tables}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${_hk_motion_tables} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/data
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_tables.cmake
  DEPENDS ${_hk_motion_data} "${CMAKE_CURRENT_SOURCE_DIR}/embed_tables.cmake"
  COMMENT "Embedding the motion joint-name tables"
  VERBATIM)

set(HK_MOTION_CORE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/hk_bvh.c
  ${CMAKE_CURRENT_SOURCE_DIR}/hk_map.c
  ${CMAKE_CURRENT_SOURCE_DIR}/hk_retarget.c)
add_library(hk_motion_core STATIC ${HK_MOTION_CORE_SOURCES} "${_hk_motion_tables}")
target_include_directories(hk_motion_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_motion_core PUBLIC hanimkit::sdk hk_common m)
set_target_properties(hk_motion_core PROPERTIES C_VISIBILITY_PRESET hidden
                      POSITION_INDEPENDENT_CODE ON)

hanimkit_add_plugin(hanimkit-motion SOURCES motion_plugin.c LIBRARIES hk_motion_core)

# libFuzzer target for the BVH reader (configure with CC=clang -DHANIMKIT_FUZZ=ON; run with
# tests/fuzz/run.sh bvh SECONDS).
if(HANIMKIT_FUZZ)
  add_executable(hk_fuzz_bvh fuzz/fuzz_bvh.c)
  target_link_libraries(hk_fuzz_bvh PRIVATE hk_motion_core)
  target_link_options(hk_fuzz_bvh PRIVATE -fsanitize=fuzzer)
endif()
