# libFuzzer targets for the io parsers (configure with CC=clang -DHANIMKIT_FUZZ=ON; run with
# tests/fuzz/run.sh ply|obj|lnd|plygz SECONDS).
foreach(_t ply obj lnd plygz)
  add_executable(hk_fuzz_${_t} fuzz_${_t}.c)
  target_link_libraries(hk_fuzz_${_t} PRIVATE hk_io_core)
  target_link_options(hk_fuzz_${_t} PRIVATE -fsanitize=fuzzer)
endforeach()
