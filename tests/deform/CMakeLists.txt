# Tests of the hanimkit-deform plugin and metrics.deform: the cores (cmocka, analytic cylinder
# cases) and the pipeline through the host.
if(TARGET hk_deform_core AND TARGET hk_metrics_core)
  hk_add_test(test_deform SOURCES test_deform.c LIBRARIES hk_deform_core hk_metrics_core
              TIMEOUT 300 LABELS deform)
endif()
