# Real glTF clients on export.gltf: the Khronos glTF validator and three.js GLTFLoader under
# node (scripts/setup-node.sh installs tests/gltf/node_modules; without it the test skips with
# 77), and Blender's glTF importer (skips with 77 when Blender is absent).
find_program(HK_PYTHON3 NAMES python3)
if(TARGET hanimkit AND HK_PYTHON3)
  add_test(NAME test_gltf_clients
           COMMAND ${HK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_gltf.py
                   $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                   ${HANIMKIT_SHARED_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/clients)
  # label shared: it runs the avg_female scan, so with ../shared present a skip is a failure
  set_tests_properties(test_gltf_clients PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS "gltf;shared"
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
if(TARGET hanimkit AND HK_PYTHON3)
  add_test(NAME test_gltf_blender
           COMMAND ${HK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_blender.py
                   $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                   ${CMAKE_CURRENT_BINARY_DIR}/blender)
  set_tests_properties(test_gltf_blender PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 900 LABELS gltf
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
