# Tests of the hanimkit-metrics plugin: the core (cmocka) and `hanimkit measure` end to end.
if(TARGET hk_metrics_core)
  hk_add_test(test_metrics_distance SOURCES test_distance.c LIBRARIES hk_metrics_core
              TIMEOUT 300 LABELS metrics)
  hk_add_test(test_metrics_anthro SOURCES test_anthro.c LIBRARIES hk_metrics_core
              TIMEOUT 300 LABELS metrics)
  if(TARGET hk_wref_core AND TARGET hk_io_core AND TARGET hanimkit)
    hk_add_test(test_metrics_wref SOURCES test_wref.c LIBRARIES hk_wref_core hk_io_core
                DEPENDS hanimkit hk_all_plugins TIMEOUT 600 LABELS metrics SHARED)
  endif()
  if(TARGET hanimkit AND TARGET hk_io_core)
    hk_add_test(test_metrics_cli SOURCES test_metrics_cli.c LIBRARIES hk_io_core
                DEPENDS hanimkit hk_all_plugins TIMEOUT 600 LABELS metrics)
    hk_add_test(test_metrics_anthro_cli SOURCES test_anthro_cli.c DEPENDS hanimkit hk_all_plugins
                TIMEOUT 600 LABELS metrics SHARED)
  endif()
endif()
