# Tests of plugins/common functions that no plugin's test suite covers.
hk_add_test(test_common_subdivide SOURCES test_subdivide.c LIBRARIES hk_common TIMEOUT 60)
hk_add_test(test_common_segment_hit SOURCES test_segment_hit.c LIBRARIES hk_common TIMEOUT 60)
