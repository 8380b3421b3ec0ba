find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# Locations the tests need: the host binary, the build's plugin folder, the source tree and,
# when present, the shared test data (../shared beside the checkout).
get_filename_component(HANIMKIT_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" ABSOLUTE)
set(HK_TEST_DEFS
  HK_TEST_HOST="$<TARGET_FILE:hanimkit>"
  HK_TEST_PLUGIN_DIR="${HANIMKIT_BUILD_PLUGIN_DIR}"
  HK_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  HK_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
  HK_TEST_SHARED_DIR="${HANIMKIT_SHARED_DIR}")

add_library(hk_testutil STATIC testutil/hk_testutil.c)
target_include_directories(hk_testutil PUBLIC testutil)
target_compile_definitions(hk_testutil PUBLIC ${HK_TEST_DEFS})
target_link_libraries(hk_testutil PUBLIC PkgConfig::CMOCKA hanimkit::sdk m)

# hk_add_test(NAME SOURCES ... [LIBRARIES ...] [LABELS ...] [DEPENDS targets...] [TIMEOUT s]
#             [SHARED]): one cmocka executable, one ctest. A test that skipped (HK_SKIP) exits
# 77, shown by ctest as Skipped. SHARED marks a test that needs ../shared/data (label
# "shared"): scripts/test.sh fails when such a test skipped while ../shared is there.
function(hk_add_test name)
  cmake_parse_arguments(T "SHARED" "TIMEOUT" "SOURCES;LIBRARIES;LABELS;DEPENDS" ${ARGN})
  if(T_SHARED)
    list(APPEND T_LABELS shared)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE hk_testutil ${T_LIBRARIES})
  # Tests that run the host need it and the plugins built: DEPENDS hanimkit hk_all_plugins.
  if(T_DEPENDS)
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT} SKIP_RETURN_CODE 77
                       ENVIRONMENT "HANIMKIT_PLUGIN_PATH=;CMOCKA_MESSAGE_OUTPUT=stdout")
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
  endif()
endfunction()

file(GLOB _test_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "*")
list(SORT _test_dirs)
foreach(_d IN LISTS _test_dirs)
  if(IS_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/${_d}"
     AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${_d}/CMakeLists.txt")
    add_subdirectory(${_d})
  endif()
endforeach()
