# Tests of the hanimkit-motion plugin and plugins/common/hk_anim_export.
if(TARGET hk_motion_core)
  hk_add_test(test_bvh SOURCES test_bvh.c LIBRARIES hk_motion_core TIMEOUT 300 LABELS motion)
endif()
if(TARGET hk_motion_core)
  hk_add_test(test_retarget SOURCES test_retarget.c LIBRARIES hk_motion_core TIMEOUT 300
              LABELS motion)
endif()
if(TARGET hk_motion_core)
  hk_add_test(test_anim_export SOURCES test_anim_export.c LIBRARIES hk_motion_core TIMEOUT 300
              LABELS motion)
endif()
if(TARGET hk_motion_core AND TARGET hanimkit)
  hk_add_test(test_motion_cli SOURCES test_motion_cli.c LIBRARIES hk_motion_core
              DEPENDS hanimkit hk_all_plugins TIMEOUT 600 LABELS motion)
endif()
