# weights.smooth and weights.limit: the core (hand-made rows and meshes) and end to end through
# the host on the synthetic body (weights.linear, then limit, read back from the X3D).
if(TARGET hk_wpost_core)
  hk_add_test(test_weights_post SOURCES test_wpost.c LIBRARIES hk_wpost_core
              DEPENDS hanimkit hk_all_plugins TIMEOUT 600 LABELS weights)
endif()
