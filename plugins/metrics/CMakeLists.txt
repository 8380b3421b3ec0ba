# hanimkit-metrics: metrics.distance (mesh against reference: distances, colour, mesh quality),
# metrics.deform (deformation quality over posed meshes).
# The core is a static library so tests/metrics can call it directly.
add_library(hk_metrics_core STATIC hk_metrics.c hk_patch_metrics.c hk_deform_metrics.c)
target_include_directories(hk_metrics_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_metrics_core PUBLIC hk_common hanimkit::sdk m)
set_target_properties(hk_metrics_core PROPERTIES C_VISIBILITY_PRESET hidden)

hanimkit_add_plugin(hanimkit-metrics SOURCES metrics_plugin.c metrics_deform.c
                    LIBRARIES hk_metrics_core)
