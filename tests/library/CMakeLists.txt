# hanimkit library in headless Chromium (playwright-core from tests/library/node_modules, which
# scripts/setup-node.sh installs; /usr/bin/chromium from Debian). Skips with 77 without them.
find_program(HK_NODE NAMES node nodejs)
if(TARGET hanimkit AND HK_NODE)
  add_test(NAME test_library_browser
           COMMAND ${HK_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_library.mjs
                   $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                   ${HANIMKIT_SHARED_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/work)
  # label shared: it runs the six shared bodies, so with ../shared present a skip is a failure
  set_tests_properties(test_library_browser PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "library;shared"
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
