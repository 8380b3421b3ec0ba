# hanimkit view's page in a real browser: Debian's chromium, headless with SwiftShader WebGL2,
# driven by playwright-core (scripts/setup-node.sh installs it and three.js; without them, or
# without chromium, the test skips with 77).
find_program(HK_PYTHON3 NAMES python3)
if(TARGET hanimkit AND HK_PYTHON3)
  add_test(NAME test_view_browser
           COMMAND ${HK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_view.py
                   $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                   ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(test_view_browser PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "view;browser"
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
# the .glb reader and the page writer under valgrind; it cannot run sanitizer builds, the
# release configuration runs it.
if(TARGET hanimkit AND NOT HANIMKIT_SANITIZE)
  add_test(NAME test_view_valgrind
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/view_valgrind.sh $<TARGET_FILE:hanimkit>
                   ${CMAKE_SOURCE_DIR}/tests/fuzz/corpus/glb/small.glb
                   ${CMAKE_CURRENT_BINARY_DIR}/valgrind)
  set_tests_properties(test_view_valgrind PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS "view;valgrind"
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
