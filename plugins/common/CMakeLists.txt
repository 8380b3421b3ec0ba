# hk_common: shared algorithms for plugins (not part of the public ABI).
file(GLOB _common_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.c")
list(REMOVE_ITEM _common_src "${CMAKE_CURRENT_SOURCE_DIR}/hk_sparse.c")
add_library(hk_common STATIC ${_common_src})
target_include_directories(hk_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_common PUBLIC hanimkit::sdk m)
set_target_properties(hk_common PROPERTIES C_VISIBILITY_PRESET hidden)
# Sparse solves (hk_sparse) use SuiteSparse CHOLMOD (Debian: libsuitesparse-dev). A library of
# their own, so only the plugins that solve link CHOLMOD; without it those plugins (holefill,
# weights) are skipped, with a message, and everything else builds.
find_path(HK_CHOLMOD_INCLUDE suitesparse/cholmod.h)
find_library(HK_CHOLMOD_LIBRARY cholmod)
if(HK_CHOLMOD_INCLUDE AND HK_CHOLMOD_LIBRARY)
  add_library(hk_sparse STATIC hk_sparse.c)
  target_include_directories(hk_sparse PRIVATE "${HK_CHOLMOD_INCLUDE}")
  target_link_libraries(hk_sparse PUBLIC hk_common ${HK_CHOLMOD_LIBRARY})
  set_target_properties(hk_sparse PROPERTIES C_VISIBILITY_PRESET hidden)
else()
  message(WARNING "SuiteSparse CHOLMOD not found (suitesparse/cholmod.h: ${HK_CHOLMOD_INCLUDE}, "
          "libcholmod: ${HK_CHOLMOD_LIBRARY}): the plugins that solve sparse systems "
          "(hanimkit-holefill, hanimkit-weights) and their tests are skipped. Install "
          "libsuitesparse-dev (Debian) to build them.")
endif()

# libFuzzer target for the JSON reader (tests/fuzz/run.sh json SECONDS).
if(HANIMKIT_FUZZ)
  add_executable(hk_fuzz_json fuzz/fuzz_json.c)
  target_link_libraries(hk_fuzz_json PRIVATE hk_common)
  target_link_options(hk_fuzz_json PRIVATE -fsanitize=fuzzer)
endif()
