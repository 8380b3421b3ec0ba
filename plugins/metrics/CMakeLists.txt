# hanimkit-metrics: metrics.distance (mesh against reference: distances, colour, mesh quality),
# metrics.deform (deformation quality over posed meshes), metrics.anthropometry (body
# measurements) and metrics.weights_reference (skin weights against MakeHuman's artist weights).
# The cores are static libraries so tests/metrics can call them directly.
add_library(hk_metrics_core STATIC hk_metrics.c hk_patch_metrics.c hk_deform_metrics.c
            hk_anthro.c hk_deform_ref.c)
target_include_directories(hk_metrics_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_metrics_core PUBLIC hk_common hanimkit::sdk m)
set_target_properties(hk_metrics_core PROPERTIES C_VISIBILITY_PRESET hidden)

add_library(hk_wref_core STATIC hk_wref.c hk_wref_map.c)
target_include_directories(hk_wref_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_wref_core PUBLIC hk_common m)
set_target_properties(hk_wref_core PROPERTIES C_VISIBILITY_PRESET hidden)

# metrics.weights_reference reads clean.ply through the host (hanimkit.mesh_reader/1) and the
# gzip'd JSON files with the io plugin's hk_io_slurp.
# metrics.deform_reference skins the reference weights with plugins/deform's core.
hanimkit_add_plugin(hanimkit-metrics SOURCES metrics_plugin.c metrics_deform.c metrics_anthro.c
                    metrics_deform_ref.c metrics_json.c
                    LIBRARIES hk_metrics_core hk_wref_core hk_io_core hk_deform_core hk_common)
