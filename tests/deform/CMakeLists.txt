# Tests of the hanimkit-deform plugin and metrics.deform: the cores (cmocka, analytic cylinder
# cases) and the pipeline through the host.
if(TARGET hk_deform_core AND TARGET hk_metrics_core)
  hk_add_test(test_deform SOURCES test_deform.c LIBRARIES hk_deform_core hk_metrics_core
              TIMEOUT 300 LABELS deform)
endif()
if(TARGET hanimkit AND TARGET hk_deform_core)
  hk_add_test(test_deform_cli SOURCES test_deform_cli.c DEPENDS hanimkit hk_all_plugins
              TIMEOUT 600 LABELS deform)
  # The same program's groups that need data from outside the checkout: exit 77 without it.
  foreach(_g frames shared)
    add_test(NAME test_deform_cli_${_g} COMMAND test_deform_cli ${_g})
    set_tests_properties(test_deform_cli_${_g} PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                         LABELS deform
                         ENVIRONMENT "HANIMKIT_PLUGIN_PATH=;CMOCKA_MESSAGE_OUTPUT=stdout")
  endforeach()
  # needs ../shared/data: scripts/test.sh fails if it skipped while that folder is there
  set_tests_properties(test_deform_cli_shared PROPERTIES LABELS "deform;shared")
endif()
