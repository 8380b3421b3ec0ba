# Core tests: ABI checks, pipelines, options, CLI exit codes, atomic outputs.
set(FX_DIR "${CMAKE_BINARY_DIR}/test-plugins")
hanimkit_add_plugin(fx_stages SOURCES fixtures/fx_stages.c LIBRARIES m
                    OUTPUT_DIRECTORY "${FX_DIR}/good" NO_INSTALL)
set(_fx_targets fx_stages)
foreach(_case IN ITEMS 1 2 3 4 5 6 7 8)
  set(_n fx_broken${_case})
  add_library(${_n} MODULE fixtures/fx_broken.c)
  target_link_libraries(${_n} PRIVATE hanimkit::sdk)
  target_compile_definitions(${_n} PRIVATE FX_CASE=${_case})
  set_target_properties(${_n} PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY "${FX_DIR}/broken")
  list(APPEND _fx_targets ${_n})
endforeach()

# A plugin built against the frozen ABI 1.0 headers (tests/core/abi_1_0), not the SDK's: the
# current host must load and run it.
add_library(fx_abi10 MODULE fixtures/fx_abi10.c)
target_include_directories(fx_abi10 BEFORE PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/abi_1_0")
set_target_properties(fx_abi10 PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY "${FX_DIR}/abi10")
list(APPEND _fx_targets fx_abi10)

hk_add_test(test_core_cli SOURCES test_cli.c DEPENDS hanimkit ${_fx_targets}
            LIBRARIES hanimkit_core)
target_compile_definitions(test_core_cli PRIVATE HK_FX_DIR="${FX_DIR}")
hk_add_test(test_core_units SOURCES test_units.c LIBRARIES hanimkit_core)

# valgrind cannot run sanitizer builds; the release configuration runs it.
if(NOT HANIMKIT_SANITIZE)
  add_test(NAME test_core_valgrind
           COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/test_valgrind.sh" "$<TARGET_FILE:hanimkit>"
                   "${FX_DIR}/good" "${CMAKE_SOURCE_DIR}" "${CMAKE_BINARY_DIR}/test-tmp/valgrind")
  set_tests_properties(test_core_valgrind PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=")
endif()
