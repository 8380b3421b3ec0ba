# hanimkit-render: render.preview (three-view PNG through OSMesa and libpng; Debian:
# libosmesa6-dev, libpng-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HK_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(HK_LIBPNG REQUIRED IMPORTED_TARGET libpng)

# The renderer core, shared by the plugin and the benchmark.
add_library(hk_render_core STATIC hk_render.c hk_png.c)
target_include_directories(hk_render_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_render_core PUBLIC hk_common hanimkit::sdk PkgConfig::HK_OSMESA
                      PkgConfig::HK_LIBPNG m)
set_target_properties(hk_render_core PROPERTIES C_VISIBILITY_PRESET hidden)

hanimkit_add_plugin(hanimkit-render SOURCES render_plugin.c LIBRARIES hk_render_core)
