# bench_render: render.preview's three-view image (OSMesa draw + PNG) of a 50k-triangle body.
if(TARGET hk_render_core AND TARGET hk_synth_core)
  add_executable(bench_render bench_render.c)
  target_link_libraries(bench_render PRIVATE hk_render_core hk_synth_core hk_common)
endif()
