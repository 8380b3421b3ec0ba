# hanimkit-x3d: read.x3d (the H-Anim humanoid of an X3D file, parsed with libxml2; Debian:
# libxml2-dev), so `hanimkit info body.x3d` works on the project's own output.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HK_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
hanimkit_add_plugin(hanimkit-x3d SOURCES x3d_plugin.c LIBRARIES PkgConfig::HK_LIBXML2 m)
