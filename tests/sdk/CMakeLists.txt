# The SDK as a third party uses it: install, then build the template plugin out of tree.
add_test(NAME test_sdk_out_of_tree
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_out_of_tree.sh" "${CMAKE_SOURCE_DIR}"
                 "${CMAKE_BINARY_DIR}" "${CMAKE_BINARY_DIR}/test-tmp/out-of-tree")
set_tests_properties(test_sdk_out_of_tree PROPERTIES TIMEOUT 600 ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")

# Every in-tree plugin: one exported symbol, no mutable global state.
if(HANIMKIT_SANITIZE)
  set(_hyg_mode sanitize)
else()
  set(_hyg_mode release)
endif()
add_test(NAME test_sdk_plugin_hygiene
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_plugin_hygiene.sh"
                 "${HANIMKIT_BUILD_PLUGIN_DIR}" ${_hyg_mode})
