# bench_weights: every weighting scheme of this build and Blender's bone heat (Debian
# `blender`, run headless by bench_weights) on the shared bodies, scored against MakeHuman's
# artist weights. Needs the host and all plugins built: cmake --build build --target
# bench_weights hanimkit hk_all_plugins.
if(TARGET hk_io_core AND TARGET hk_wref_core AND TARGET hanimkit)
  get_filename_component(_hk_shared "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
  add_executable(bench_weights bench_weights.c)
  target_link_libraries(bench_weights PRIVATE hk_wref_core hk_io_core hk_common m)
  target_compile_definitions(bench_weights PRIVATE
    HK_BENCH_SHARED_DIR="${_hk_shared}"
    HK_BENCH_HOST="$<TARGET_FILE:hanimkit>"
    HK_BENCH_PLUGIN_DIR="${HANIMKIT_BUILD_PLUGIN_DIR}"
    HK_BENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(bench_weights hanimkit hk_all_plugins)
endif()
