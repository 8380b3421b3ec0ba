find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
# Experiment plots as PNG: the host renders its own SVG through librsvg and cairo.
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)

# The host's logic is a static library so the unit tests can link it; main.c, hk_cli.c and one
# hk_cmd_NAME.c per verb are only the CLI.
file(GLOB _core_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.c")
list(FILTER _core_src EXCLUDE REGEX "/(main|hk_cli|hk_cmd_[A-Za-z0-9_]+)\\.c$")
file(GLOB _cli_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/hk_cmd_*.c")
add_library(hanimkit_core STATIC ${_core_src})
target_include_directories(hanimkit_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(hanimkit_core PUBLIC hanimkit::sdk PkgConfig::YAML PkgConfig::RSVG
                      ${CMAKE_DL_LIBS} m)
target_compile_definitions(hanimkit_core PUBLIC HANIMKIT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(hanimkit_core PRIVATE
  HANIMKIT_BUILD_PLUGIN_DIR="${HANIMKIT_BUILD_PLUGIN_DIR}"
  HANIMKIT_BUILD_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  HANIMKIT_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${HANIMKIT_PLUGIN_INSTALL_DIR}"
  HANIMKIT_REL_PLUGIN_DIR="../${HANIMKIT_PLUGIN_INSTALL_DIR}")

# `hanimkit library` writes library.js and library.css from host/library into every site.
set(_lib_assets "${CMAKE_CURRENT_BINARY_DIR}/hk_library_assets.c")
add_custom_command(OUTPUT "${_lib_assets}"
  COMMAND ${CMAKE_COMMAND} -DOUT=${_lib_assets} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/library
          -P ${CMAKE_CURRENT_SOURCE_DIR}/library/embed_assets.cmake
  DEPENDS library/library.js library/library.css library/embed_assets.cmake
  COMMENT "Embedding the library site's script and style")
add_executable(hanimkit src/main.c src/hk_cli.c ${_cli_src} "${_lib_assets}")
target_link_libraries(hanimkit PRIVATE hanimkit_core)
if(HANIMKIT_SANITIZE)
  # main.c sets the sanitizer runtime's default options (see there why)
  target_compile_definitions(hanimkit PRIVATE HANIMKIT_SANITIZER_BUILD=1)
endif()
# Plugins resolve nothing from the host at link time (they get hk_host), so no -rdynamic.
install(TARGETS hanimkit RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if(HANIMKIT_FUZZ)
  add_subdirectory(fuzz)
endif()
