# hanimkit-deform: pose.test, pose.frames, deform.lbs, deform.dqs. The core is a static library
# so tests/deform and bench/deform call it directly.
add_library(hk_deform_core STATIC hk_pose.c hk_skin.c)
target_include_directories(hk_deform_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_deform_core PUBLIC hk_common hanimkit::sdk m)
set_target_properties(hk_deform_core PROPERTIES C_VISIBILITY_PRESET hidden
                      POSITION_INDEPENDENT_CODE ON)
hanimkit_add_plugin(hanimkit-deform SOURCES deform_plugin.c LIBRARIES hk_deform_core)
