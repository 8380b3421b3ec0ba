# libFuzzer targets for the io parsers (configure with CC=clang -DHANIMKIT_FUZZ=ON).
# The parser sources are compiled into each target so libFuzzer sees their coverage.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "HANIMKIT_FUZZ needs clang (CC=clang); io fuzz targets skipped")
  return()
endif()
find_package(ZLIB REQUIRED)
foreach(_t ply obj lnd plygz)
  add_executable(hk_fuzz_${_t} fuzz_${_t}.c ${HK_IO_CORE_SOURCES}
                 "${PROJECT_SOURCE_DIR}/plugins/common/hk_caesar.c")
  target_include_directories(hk_fuzz_${_t} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/.."
                             "${PROJECT_SOURCE_DIR}/plugins/common")
  target_link_libraries(hk_fuzz_${_t} PRIVATE hanimkit::sdk ZLIB::ZLIB m)
  target_compile_options(hk_fuzz_${_t} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=undefined)
  target_link_options(hk_fuzz_${_t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
