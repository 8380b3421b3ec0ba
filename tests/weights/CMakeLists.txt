# weights.heat / weights.geodesic: the cores on exact test meshes and the synthetic body, and
# the stages through the host on every shared body's clean.ply.
if(TARGET hk_wbind_core)
  hk_add_test(test_wbind_core SOURCES test_wbind_core.c
              LIBRARIES hk_wbind_core hanim_testbody hk_hanim_core hk_common LABELS weights
              TIMEOUT 600)
  hk_add_test(test_wbind_cli SHARED SOURCES test_wbind_cli.c LIBRARIES hk_common
              DEPENDS hanimkit hk_all_plugins LABELS weights TIMEOUT 1200)
  set_tests_properties(test_wbind_cli PROPERTIES SKIP_RETURN_CODE 77)
  target_include_directories(test_wbind_core PRIVATE "${CMAKE_SOURCE_DIR}/tests/hanim")
endif()
# weights.smooth and weights.limit: the core (hand-made rows and meshes) and end to end through
# the host on the synthetic body (weights.linear, then limit, read back from the X3D).
if(TARGET hk_wpost_core)
  hk_add_test(test_weights_post SOURCES test_wpost.c LIBRARIES hk_wpost_core
              DEPENDS hanimkit hk_all_plugins TIMEOUT 600 LABELS weights)
endif()
