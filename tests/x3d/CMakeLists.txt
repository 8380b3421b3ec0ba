# read.x3d through `hanimkit info` on the project's own export.x3d output; the expected counts
# come from Python's xml.etree (x3d_counts.py).
if(TARGET hanimkit-x3d)
  hk_add_test(test_x3d_cli SOURCES test_x3d_cli.c DEPENDS hanimkit hk_all_plugins LABELS x3d
              TIMEOUT 900)
  set_tests_properties(test_x3d_cli PROPERTIES SKIP_RETURN_CODE 77)
endif()

# read.x3d under valgrind: tests/render/test_render_valgrind.sh.
