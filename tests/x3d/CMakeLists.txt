# read.x3d through `hanimkit info` on the project's own export.x3d output; the expected counts
# come from Python's xml.etree (x3d_counts.py).
if(TARGET hanimkit-x3d)
  hk_add_test(test_x3d_cli SOURCES test_x3d_cli.c DEPENDS hanimkit hk_all_plugins LABELS x3d
              TIMEOUT 900)
  set_tests_properties(test_x3d_cli PROPERTIES SKIP_RETURN_CODE 77)
endif()

# valgrind cannot run sanitizer builds; the release configuration runs it.
if(TARGET hanimkit-x3d AND NOT HANIMKIT_SANITIZE)
  add_test(NAME test_x3d_valgrind
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_x3d_valgrind.sh" "$<TARGET_FILE:hanimkit>"
                   "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/test-tmp/x3d-valgrind")
  set_tests_properties(test_x3d_valgrind PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                       LABELS x3d ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
