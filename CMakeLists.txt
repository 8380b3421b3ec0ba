cmake_minimum_required(VERSION 3.18)
project(hanimkit VERSION 0.1.0 DESCRIPTION "Scans to animated H-Anim humanoids" LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Warnings as errors belong to CI (scripts/test.sh turns them on); a user's build must not fail
# on a warning a newer compiler adds.
option(HANIMKIT_WERROR "Treat warnings as errors" OFF)
option(HANIMKIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HANIMKIT_BUILD_TESTS "Build the test suite" ON)
option(HANIMKIT_BUILD_BENCH "Build the benchmarks" ON)
option(HANIMKIT_FUZZ "Build libFuzzer targets (needs clang)" OFF)

include(GNUInstallDirs)
# Where installed plugins live, relative to the prefix; the host also looks there.
set(HANIMKIT_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/hanimkit/plugins")
# Every in-tree plugin lands in one folder so the host finds them from the build tree.
set(HANIMKIT_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")

# C only: the C++ benchmark harnesses compile third-party headers (CGAL) with their defaults.
add_compile_options("$<$<COMPILE_LANGUAGE:C>:-Wall;-Wextra;-Wshadow;-Wstrict-prototypes;-Wmissing-prototypes;-Wformat=2;-Wno-unused-parameter>")
if(HANIMKIT_WERROR)
  add_compile_options("$<$<COMPILE_LANGUAGE:C>:-Werror>")
endif()
add_compile_definitions(_XOPEN_SOURCE=700)
if(HANIMKIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# A fuzz build instruments every library, so a fuzz target links the same core libraries as the
# plugins (and sees their coverage) instead of recompiling a hand-kept list of their sources.
if(HANIMKIT_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HANIMKIT_FUZZ needs clang: configure with CC=clang")
  endif()
  add_compile_options(-g -O1 -fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/sdk/cmake")
add_subdirectory(sdk)
add_subdirectory(plugins)
get_property(_hk_plugins GLOBAL PROPERTY HANIMKIT_PLUGIN_TARGETS)
add_custom_target(hk_all_plugins)
if(_hk_plugins)
  add_dependencies(hk_all_plugins ${_hk_plugins})
endif()
add_subdirectory(host)
if(HANIMKIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HANIMKIT_BUILD_BENCH AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()

install(DIRECTORY pipelines/ DESTINATION "${CMAKE_INSTALL_DATADIR}/hanimkit/pipelines"
        FILES_MATCHING PATTERN "*.yaml")
