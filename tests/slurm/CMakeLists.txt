# A real single-node Slurm: a 3-shard job array must merge into the local batch's report.
add_test(NAME test_slurm_shards
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_slurm.sh" "$<TARGET_FILE:hanimkit>"
                 "${CMAKE_BINARY_DIR}/test-plugins/good" "${CMAKE_BINARY_DIR}/test-tmp/slurm")
set_tests_properties(test_slurm_shards PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
