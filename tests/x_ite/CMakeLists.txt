# A real third-party X3D browser on our X3D output: X_ITE (npm x_ite / x_ite-node, headless under
# Node) loads the paper pipeline's body.x3d and every LOA-1 joint must deform the skin; and
# view3dscene renders it (at rest and animated) under Xvfb.
# scripts/setup-node.sh installs tests/x_ite/node_modules; without it (or without node) the
# tests skip with exit code 77.
find_program(HK_PYTHON3 NAMES python3)
if(TARGET hanimkit AND HK_PYTHON3)
  foreach(_mode humanoid animation)
    set(_args "")
    if(_mode STREQUAL "animation")
      set(_args --animation)
    endif()
    add_test(NAME test_x_ite_${_mode}
             COMMAND ${HK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_humanoid.py
                     $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                     ${CMAKE_CURRENT_BINARY_DIR}/${_mode} ${_args})
    set_tests_properties(test_x_ite_${_mode} PROPERTIES
                         SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS x_ite
                         ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
  endforeach()
  # A second client: view3dscene renders body.x3d under Xvfb (Debian view3dscene, xvfb, xauth).
  add_test(NAME test_view3dscene_render
           COMMAND ${HK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_render.py
                   $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                   ${CMAKE_CURRENT_BINARY_DIR}/render)
  set_tests_properties(test_view3dscene_render PROPERTIES
                       SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS x_ite
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()

# X_ITE plays the exported animation: joint rotations at given times match motion.bvh.
if(TARGET hanimkit AND HK_PYTHON3)
  add_test(NAME test_x_ite_playback
           COMMAND ${HK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_motion_playback.py
                   $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                   ${CMAKE_CURRENT_BINARY_DIR}/playback)
  set_tests_properties(test_x_ite_playback PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                       LABELS x_ite ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()

# view3dscene (no H-Anim skinning) animates the VRML97 body whose Segments carry their own
# triangles (export.vrml skin: segments).
if(TARGET hanimkit AND HK_PYTHON3)
  add_test(NAME test_view3dscene_vrml_segments
           COMMAND ${HK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_vrml_segments.py
                   $<TARGET_FILE:hanimkit> ${CMAKE_SOURCE_DIR}/pipelines
                   ${CMAKE_CURRENT_BINARY_DIR}/vrml_segments)
  set_tests_properties(test_view3dscene_vrml_segments PROPERTIES SKIP_RETURN_CODE 77
                       TIMEOUT 900 LABELS x_ite ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
