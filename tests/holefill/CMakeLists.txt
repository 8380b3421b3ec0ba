# Tests of the hanimkit-holefill plugin: the cores (cmocka) and the CLI end to end.
if(TARGET hk_holefill_core)
  add_library(hf_testmesh STATIC hf_testmesh.c)
  target_link_libraries(hf_testmesh PUBLIC hk_holefill_core hk_common)
  hk_add_test(test_holefill_core SOURCES test_holefill_core.c
              LIBRARIES hf_testmesh hk_holefill_core hk_metrics_core hk_common
              TIMEOUT 300 LABELS holefill)
  if(TARGET hanimkit)
    hk_add_test(test_holefill_cli SHARED SOURCES test_holefill_cli.c LIBRARIES hk_io_core m
                DEPENDS hanimkit hk_all_plugins TIMEOUT 900 LABELS holefill)
  endif()
endif()
# hk_topo_build (sort-based) against the hash-map build it replaced, output for output.
if(TARGET hk_io_core)
  hk_add_test(test_holefill_topo_sort SHARED SOURCES test_topo_sort.c LIBRARIES hk_io_core hk_common
              TIMEOUT 300 LABELS holefill)
endif()
