add_library(hanim_testbody STATIC hanim_testbody.c)
target_link_libraries(hanim_testbody PUBLIC hk_hanim_core hk_synth_core hk_common)

hk_add_test(test_hanim_core SOURCES test_hanim_core.c LIBRARIES hanim_testbody hk_hanim_core
            LABELS hanim TIMEOUT 300)
# End to end through the host: paper.yaml on the synthetic body and every shared body.
hk_add_test(test_hanim_cli SHARED SOURCES test_hanim_cli.c LIBRARIES hk_common
            DEPENDS hanimkit hk_all_plugins LABELS hanim TIMEOUT 1200)
# segment.planes and weights.linear cancelled while they work.
hk_add_test(test_hanim_cancel SOURCES test_hanim_cancel.c DEPENDS hanimkit hk_all_plugins
            LABELS hanim TIMEOUT 600)
# export.gltf's weight limit and exact quantisation.
hk_add_test(test_gltf_core SOURCES test_gltf_core.c LIBRARIES hk_hanim_core LABELS hanim gltf
            TIMEOUT 60)
# weights.linear on avg_male posed: no armpit spike, no hip sliver (exit 77 without ../shared).
hk_add_test(test_hanim_linear_shared SHARED SOURCES test_hanim_linear_shared.c
            DEPENDS hanimkit hk_all_plugins LABELS hanim weights TIMEOUT 600)
