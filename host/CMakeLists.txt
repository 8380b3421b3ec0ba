find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)
# Experiment plots as PNG: the host renders its own SVG through librsvg and cairo.
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)

# The host's logic is a static library so the unit tests can link it; main.c, hk_cli.c and one
# hk_cmd_NAME.c per verb are only the CLI.
file(GLOB _core_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.c")
list(FILTER _core_src EXCLUDE REGEX "/(main|hk_cli|hk_cmd_[A-Za-z0-9_]+)\\.c$")
file(GLOB _cli_src CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/hk_cmd_*.c")
# hanimkit view's page template and app, compiled in (the page inlines them with three.js)
set(_view_src "${CMAKE_CURRENT_SOURCE_DIR}/viewer")
set(_view_gen "${CMAKE_CURRENT_BINARY_DIR}/hk_view_assets.c")
set(_embed "${PROJECT_SOURCE_DIR}/plugins/hanim/embed.cmake")
add_custom_command(
  OUTPUT "${_view_gen}"
  COMMAND ${CMAKE_COMMAND} -DIN=${_view_src}/view.html -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hk_view_html.c
          -DNAME=hk_view_html -P ${_embed}
  COMMAND ${CMAKE_COMMAND} -DIN=${_view_src}/view.js -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hk_view_js.c
          -DNAME=hk_view_js -P ${_embed}
  COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_CURRENT_BINARY_DIR}/hk_view_html.c
          ${CMAKE_CURRENT_BINARY_DIR}/hk_view_js.c > ${_view_gen}
  DEPENDS "${_view_src}/view.html" "${_view_src}/view.js" "${_embed}"
  COMMENT "Embedding the viewer page"
  VERBATIM)
add_library(hk_view_assets OBJECT "${_view_gen}")
add_library(hanimkit_core STATIC ${_core_src} $<TARGET_OBJECTS:hk_view_assets>)
target_include_directories(hanimkit_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(hanimkit_core PUBLIC hanimkit::sdk PkgConfig::YAML PkgConfig::RSVG
                      ${CMAKE_DL_LIBS} m)
target_compile_definitions(hanimkit_core PUBLIC HANIMKIT_VERSION="${PROJECT_VERSION}")
target_compile_definitions(hanimkit_core PRIVATE
  HANIMKIT_BUILD_PLUGIN_DIR="${HANIMKIT_BUILD_PLUGIN_DIR}"
  HANIMKIT_BUILD_BIN_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  HANIMKIT_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${HANIMKIT_PLUGIN_INSTALL_DIR}"
  HANIMKIT_REL_PLUGIN_DIR="../${HANIMKIT_PLUGIN_INSTALL_DIR}"
  HANIMKIT_THREE_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/hanimkit/three"
  HANIMKIT_THREE_SOURCE_DIR="${_view_src}/node_modules/three")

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
# the three.js files hanimkit view inlines, when scripts/setup-node.sh has installed them
set(_three "${_view_src}/node_modules/three")
if(EXISTS "${_three}/package.json")
  install(FILES "${_three}/package.json" "${_three}/LICENSE"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/hanimkit/three")
  install(FILES "${_three}/build/three.core.min.js" "${_three}/build/three.module.min.js"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/hanimkit/three/build")
  install(FILES "${_three}/examples/jsm/utils/BufferGeometryUtils.js"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/hanimkit/three/examples/jsm/utils")
  install(FILES "${_three}/examples/jsm/loaders/GLTFLoader.js"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/hanimkit/three/examples/jsm/loaders")
  install(FILES "${_three}/examples/jsm/controls/OrbitControls.js"
                "${_three}/examples/jsm/controls/TransformControls.js"
          DESTINATION "${CMAKE_INSTALL_DATADIR}/hanimkit/three/examples/jsm/controls")
endif()

if(HANIMKIT_FUZZ)
  add_subdirectory(fuzz)
endif()
