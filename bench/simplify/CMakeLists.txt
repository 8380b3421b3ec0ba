# bench_simplify: simplify.qem against meshoptimizer's meshopt_simplify on the shared scans.
# Built only when meshoptimizer (Debian: libmeshoptimizer-dev) and the io core are available.
find_package(meshoptimizer CONFIG QUIET)
if(meshoptimizer_FOUND AND TARGET hk_io_core AND TARGET hk_simplify_core)
  get_filename_component(_hk_shared "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
  add_executable(bench_simplify bench_simplify.c)
  target_link_libraries(bench_simplify PRIVATE hk_simplify_core hk_io_core hk_common
                        meshoptimizer::meshoptimizer m)
  target_compile_definitions(bench_simplify PRIVATE HK_BENCH_SHARED_DIR="${_hk_shared}")
else()
  message(STATUS "bench_simplify skipped (needs meshoptimizer, e.g. apt-get install libmeshoptimizer-dev)")
endif()
