# libFuzzer targets for the host's YAML parsers and its .glb reader (configure with CC=clang
# -DHANIMKIT_FUZZ=ON; run with tests/fuzz/run.sh pipeline|experiment|glb SECONDS). The host
# sources are compiled into each target so libFuzzer sees their coverage.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(WARNING "HANIMKIT_FUZZ needs clang (CC=clang); host fuzz targets skipped")
  return()
endif()
foreach(_t pipeline experiment glb)
  add_executable(hk_fuzz_${_t} fuzz_${_t}.c ${_core_src} $<TARGET_OBJECTS:hk_view_assets>)
  target_include_directories(hk_fuzz_${_t} PRIVATE "${PROJECT_SOURCE_DIR}/host/src")
  target_link_libraries(hk_fuzz_${_t} PRIVATE hanimkit::sdk PkgConfig::YAML ${CMAKE_DL_LIBS} m)
  target_compile_definitions(hk_fuzz_${_t} PRIVATE HANIMKIT_VERSION="${PROJECT_VERSION}"
    HANIMKIT_BUILD_PLUGIN_DIR="${HANIMKIT_BUILD_PLUGIN_DIR}"
    HANIMKIT_BUILD_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    HANIMKIT_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${HANIMKIT_PLUGIN_INSTALL_DIR}"
    HANIMKIT_REL_PLUGIN_DIR="../${HANIMKIT_PLUGIN_INSTALL_DIR}")
  target_compile_options(hk_fuzz_${_t} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=undefined)
  target_link_options(hk_fuzz_${_t} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
