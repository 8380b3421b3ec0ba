# Tests of the hanimkit-motion plugin and plugins/common/hk_anim_export.
if(TARGET hk_motion_core)
  hk_add_test(test_bvh SOURCES test_bvh.c LIBRARIES hk_motion_core TIMEOUT 300 LABELS motion)
endif()
if(TARGET hk_motion_core)
  hk_add_test(test_retarget SHARED SOURCES test_retarget.c LIBRARIES hk_motion_core TIMEOUT 300
              LABELS motion)
endif()
if(TARGET hk_motion_core)
  hk_add_test(test_anim_export SOURCES test_anim_export.c LIBRARIES hk_motion_core TIMEOUT 300
              LABELS motion)
endif()
if(TARGET hk_motion_core AND TARGET hanimkit)
  hk_add_test(test_motion_cli SHARED SOURCES test_motion_cli.c LIBRARIES hk_motion_core
              DEPENDS hanimkit hk_all_plugins TIMEOUT 600 LABELS motion)
endif()

# The whole animated pipeline, through the host.
add_test(NAME test_paper_motion
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_paper_motion.sh" "$<TARGET_FILE:hanimkit>"
                 "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/test-tmp/paper-motion")
set_tests_properties(test_paper_motion PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                     LABELS motion ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
