# Tests of the hanimkit-simplify plugin: the qem/cluster cores (cmocka) and the CLI end to end.
if(TARGET hk_simplify_core)
  hk_add_test(test_simplify_qem SOURCES test_qem.c simplify_testmesh.c
              LIBRARIES hk_simplify_core hk_common TIMEOUT 300 LABELS simplify)
  hk_add_test(test_simplify_cluster SOURCES test_cluster.c simplify_testmesh.c
              LIBRARIES hk_simplify_core hk_common TIMEOUT 120 LABELS simplify)
  if(TARGET hanimkit AND TARGET hk_io_core)
    hk_add_test(test_simplify_cli SHARED SOURCES test_simplify_cli.c LIBRARIES hk_io_core
                DEPENDS hanimkit hk_all_plugins TIMEOUT 600 LABELS simplify)
  endif()
endif()
