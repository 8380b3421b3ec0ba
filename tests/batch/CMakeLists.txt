# Batch runs: isolation of crashing and hanging bodies, resume after kill -9, shards + report.
hk_add_test(test_batch SHARED SOURCES test_batch.c DEPENDS hanimkit fx_stages hk_all_plugins TIMEOUT 900)
target_compile_definitions(test_batch PRIVATE HK_FX_GOOD="${CMAKE_BINARY_DIR}/test-plugins/good")
