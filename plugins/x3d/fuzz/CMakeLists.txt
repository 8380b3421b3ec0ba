# libFuzzer target for the X3D humanoid reader (configure with CC=clang -DHANIMKIT_FUZZ=ON; run
# with tests/fuzz/run.sh x3d SECONDS).
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "HANIMKIT_FUZZ needs clang (CC=clang); the X3D fuzz target is skipped")
  return()
endif()
add_executable(hk_fuzz_x3d fuzz_x3d.c ${HK_X3D_CORE_SOURCES})
target_include_directories(hk_fuzz_x3d PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/.."
                           "${PROJECT_SOURCE_DIR}/plugins/common")
target_link_libraries(hk_fuzz_x3d PRIVATE PkgConfig::HK_LIBXML2 m)
target_compile_options(hk_fuzz_x3d PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                       -fno-sanitize-recover=undefined)
target_link_options(hk_fuzz_x3d PRIVATE -fsanitize=fuzzer,address,undefined)
