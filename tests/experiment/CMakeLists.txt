# Experiments: the statistics against scipy and published tables, and the experiment verb
# end to end (roles, repeats, checks, plots, report.html, the shipped experiments).
hk_add_test(test_exp_stats SOURCES test_stats.c LIBRARIES hanimkit_core)

set(EXP_FX_DIR "${CMAKE_BINARY_DIR}/test-plugins/experiment")
hanimkit_add_plugin(fx_exp SOURCES fx_exp.c OUTPUT_DIRECTORY "${EXP_FX_DIR}/exp" NO_INSTALL)
# Built against the frozen ABI 1.1 headers, not the SDK's: the 1.2 host must load and run it.
add_library(fx_abi11 MODULE fx_abi11.c)
target_include_directories(fx_abi11 BEFORE PRIVATE "${CMAKE_SOURCE_DIR}/tests/core/abi_1_1")
set_target_properties(fx_abi11 PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${EXP_FX_DIR}/abi11")
hk_add_test(test_exp_cli SOURCES test_exp_cli.c LIBRARIES hanimkit_core
            DEPENDS hanimkit fx_exp fx_abi11 hk_all_plugins TIMEOUT 600)
target_compile_definitions(test_exp_cli PRIVATE HK_EXP_FX="${EXP_FX_DIR}/exp"
                           HK_EXP_ABI11="${EXP_FX_DIR}/abi11")
# The shipped experiments on a fresh clone beside ../shared: weights.yaml alone is 16 runs of
# the deform pipeline, so it has its own test and a long limit. Not in sanitizer builds: there
# it would take most of CI's time to repeat whole-pipeline runs whose code test_exp_cli and the
# stage tests already run under ASan+UBSan; the release configuration always runs it.
if(NOT HANIMKIT_SANITIZE)
  add_test(NAME test_exp_shipped COMMAND test_exp_cli shipped)
  set_tests_properties(test_exp_shipped PROPERTIES TIMEOUT 3000 SKIP_RETURN_CODE 77
                       LABELS "shared" ENVIRONMENT "HANIMKIT_PLUGIN_PATH=;CMOCKA_MESSAGE_OUTPUT=stdout")
endif()
