# libFuzzer targets for the host's YAML parsers (configure with CC=clang -DHANIMKIT_FUZZ=ON; run
# with tests/fuzz/run.sh pipeline|experiment SECONDS).
foreach(_t pipeline experiment)
  add_executable(hk_fuzz_${_t} fuzz_${_t}.c)
  target_link_libraries(hk_fuzz_${_t} PRIVATE hanimkit_core)
  target_link_options(hk_fuzz_${_t} PRIVATE -fsanitize=fuzzer)
endforeach()
