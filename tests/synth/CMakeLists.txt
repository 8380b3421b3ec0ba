hk_add_test(test_synth_body SOURCES test_synth_body.c LIBRARIES hk_synth_core TIMEOUT 300)
hk_add_test(test_isosurface SOURCES test_isosurface.c LIBRARIES hk_common TIMEOUT 120)
if(TARGET hanimkit AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/test_synth_cli.c")
  hk_add_test(test_synth_cli SOURCES test_synth_cli.c DEPENDS hanimkit hk_all_plugins
              TIMEOUT 300)
endif()
