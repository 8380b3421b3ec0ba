add_library(prep_testdata STATIC prep_testdata.c)
target_link_libraries(prep_testdata PUBLIC hk_testutil hk_prep_core)

hk_add_test(test_prep_topo SOURCES test_topo.c LIBRARIES hk_common LABELS prep TIMEOUT 120)
hk_add_test(test_prep_clean SHARED SOURCES test_clean.c LIBRARIES prep_testdata LABELS prep TIMEOUT 900)
hk_add_test(test_prep_orient SHARED SOURCES test_orient.c LIBRARIES prep_testdata LABELS prep TIMEOUT 900)
# End to end through the host (needs the io plugin's read.ply / read.lnd / write.ply).
hk_add_test(test_prep_cli SHARED SOURCES test_prep_cli.c LIBRARIES prep_testdata hk_common
            DEPENDS hanimkit hk_all_plugins LABELS prep TIMEOUT 300)
hk_add_test(test_prep_info SHARED SOURCES test_info.c DEPENDS hanimkit hk_all_plugins LABELS prep)
