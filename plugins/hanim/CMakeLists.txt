# hanim plugin: skeleton.landmarks, segment.planes, segment.nearest, weights.rigid,
# weights.linear, export.x3d, export.vrml, export.gltf, write.joints. The algorithm cores are a static
# library so the tests in tests/hanim call them directly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HK_YAML REQUIRED IMPORTED_TARGET yaml-0.1)

set(_hk_hanim_gen "${CMAKE_CURRENT_BINARY_DIR}/hk_hanim_data.c")
set(_hk_hanim_data "${CMAKE_CURRENT_SOURCE_DIR}/data/joints_default.tsv"
                   "${CMAKE_CURRENT_SOURCE_DIR}/data/joints_original.tsv")
add_custom_command(
  OUTPUT "${_hk_hanim_gen}"
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/data/joints_default.tsv
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hk_joints_default.c -DNAME=hkp_hanim_joints_default_tsv
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/data/joints_original.tsv
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hk_joints_original.c -DNAME=hkp_hanim_joints_original_tsv
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/hk_joints_default.c
          ${CMAKE_CURRENT_BINARY_DIR}/hk_joints_original.c > ${_hk_hanim_gen}
  DEPENDS ${_hk_hanim_data} "${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake"
  COMMENT "Embedding the hanim joint rule files"
  VERBATIM)

add_library(hk_hanim_core STATIC hk_hanim_tables.c hk_rules.c hk_segment.c hk_seg_json.c hk_planes_yaml.c
            hk_weights.c hk_model.c hk_anim_export.c hk_export.c hk_gltf.c "${_hk_hanim_gen}")
target_include_directories(hk_hanim_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_hanim_core PUBLIC hk_common PkgConfig::HK_YAML m)
set_target_properties(hk_hanim_core PROPERTIES C_VISIBILITY_PRESET hidden
                      POSITION_INDEPENDENT_CODE ON)

if(NOT DEFINED _HANIMKIT_PLUGIN_CMAKE_DIR)
  set(_HANIMKIT_PLUGIN_CMAKE_DIR "${PROJECT_SOURCE_DIR}/sdk/cmake")
endif()
hanimkit_add_plugin(hanimkit-hanim SOURCES hanim_plugin.c LIBRARIES hk_hanim_core)

# The rule files also go beside the plugin for users who want to copy and edit them.
if(DEFINED HANIMKIT_PLUGIN_INSTALL_DIR)
  install(FILES ${_hk_hanim_data} DESTINATION "${HANIMKIT_PLUGIN_INSTALL_DIR}/hanim")
elseif(DEFINED HANIMKIT_PLUGIN_DIR)
  install(FILES ${_hk_hanim_data} DESTINATION "${HANIMKIT_PLUGIN_DIR}/hanim")
endif()
