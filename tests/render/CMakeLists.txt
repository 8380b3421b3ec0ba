# render.preview through the host; the PNGs are read back by png_stats.py (python3 zlib+struct).
if(TARGET hanimkit-render)
  # test.poses, the core tests' fixture stage, stands in for a deformer's poses.
  hk_add_test(test_render_cli SOURCES test_render_cli.c DEPENDS hanimkit hk_all_plugins fx_stages
              LABELS render TIMEOUT 600)
  target_compile_definitions(test_render_cli PRIVATE
                             HK_FX_GOOD="${CMAKE_BINARY_DIR}/test-plugins/good")
  set_tests_properties(test_render_cli PROPERTIES SKIP_RETURN_CODE 77)
  add_test(NAME test_render_shared COMMAND test_render_cli shared)
  set_tests_properties(test_render_shared PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
                       LABELS "render;shared"
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=;CMOCKA_MESSAGE_OUTPUT=stdout")
endif()

# render.preview and read.x3d under valgrind; it cannot run sanitizer builds, the release
# configuration runs it.
if(TARGET hanimkit-render AND TARGET hanimkit-x3d AND NOT HANIMKIT_SANITIZE)
  find_library(HK_OSMESA_LIBRARY NAMES OSMesa REQUIRED)
  add_test(NAME test_render_valgrind
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_render_valgrind.sh"
                   "$<TARGET_FILE:hanimkit>" "${CMAKE_SOURCE_DIR}" "${HK_OSMESA_LIBRARY}"
                   "${CMAKE_BINARY_DIR}/test-tmp/render-valgrind")
  set_tests_properties(test_render_valgrind PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
                       LABELS render ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
