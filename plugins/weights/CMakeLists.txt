# weights plugins. hanimkit-weights: weights.heat, weights.geodesic (weights_plugin.c). The
# algorithm cores are a static library shared by the plugin, the tests and the benchmark.
# (weights.heat and weights.geodesic solve with CHOLMOD: without it this plugin is skipped.)
if(TARGET hk_sparse)
add_library(hk_wbind_core STATIC hk_bones.c hk_heat.c hk_geodesic.c)
target_include_directories(hk_wbind_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_wbind_core PUBLIC hk_common hk_sparse m)
set_target_properties(hk_wbind_core PROPERTIES C_VISIBILITY_PRESET hidden
                      POSITION_INDEPENDENT_CODE ON)
hanimkit_add_plugin(hanimkit-weights SOURCES weights_plugin.c LIBRARIES hk_wbind_core)
else()
  message(STATUS "hanimkit-weights skipped: it needs SuiteSparse CHOLMOD (hk_sparse)")
endif()
# hanimkit-weights-post (post_plugin.c): weights.smooth and weights.limit, post-processing of
# any weighting stage's skin weights. The core is a static library so tests/weights call it.
add_library(hk_wpost_core STATIC hk_wpost.c)
target_include_directories(hk_wpost_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_wpost_core PUBLIC hk_common m)
set_target_properties(hk_wpost_core PROPERTIES C_VISIBILITY_PRESET hidden
                      POSITION_INDEPENDENT_CODE ON)
hanimkit_add_plugin(hanimkit-weights-post SOURCES post_plugin.c LIBRARIES hk_wpost_core)
