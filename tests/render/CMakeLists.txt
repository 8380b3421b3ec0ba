# render.preview through the host; the PNGs are read back by png_stats.py (python3 zlib+struct).
if(TARGET hanimkit-render)
  hk_add_test(test_render_cli SOURCES test_render_cli.c DEPENDS hanimkit hk_all_plugins
              LABELS render TIMEOUT 600)
  set_tests_properties(test_render_cli PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME test_render_shared COMMAND test_render_cli shared)
  set_tests_properties(test_render_shared PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
                       LABELS render
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=;CMOCKA_MESSAGE_OUTPUT=stdout")
endif()
