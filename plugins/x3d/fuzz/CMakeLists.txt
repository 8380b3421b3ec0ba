# libFuzzer target for the X3D humanoid reader (configure with CC=clang -DHANIMKIT_FUZZ=ON; run
# with tests/fuzz/run.sh x3d SECONDS).
add_executable(hk_fuzz_x3d fuzz_x3d.c)
target_link_libraries(hk_fuzz_x3d PRIVATE hk_x3d_core)
target_link_options(hk_fuzz_x3d PRIVATE -fsanitize=fuzzer)
