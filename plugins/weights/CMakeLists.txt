# hanimkit-weights-post (post_plugin.c): weights.smooth and weights.limit, post-processing of
# any weighting stage's skin weights. The core is a static library so tests/weights call it.
add_library(hk_wpost_core STATIC hk_wpost.c)
target_include_directories(hk_wpost_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_wpost_core PUBLIC hk_common m)
set_target_properties(hk_wpost_core PROPERTIES C_VISIBILITY_PRESET hidden
                      POSITION_INDEPENDENT_CODE ON)
hanimkit_add_plugin(hanimkit-weights-post SOURCES post_plugin.c LIBRARIES hk_wpost_core)
