# bench_io: PLY read throughput on the shared scans and a generated 500k-triangle file.
if(TARGET hk_io_core)
  get_filename_component(_hk_shared "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
  add_executable(bench_io bench_io.c)
  target_link_libraries(bench_io PRIVATE hk_io_core)
  target_compile_definitions(bench_io PRIVATE HK_BENCH_SHARED_DIR="${_hk_shared}")
endif()
