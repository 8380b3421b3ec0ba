# hanimkit-x3d: read.x3d (the H-Anim humanoid of an X3D file, parsed with libxml2; Debian:
# libxml2-dev), so `hanimkit info body.x3d` works on the project's own output.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HK_LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)

# The reader core, shared by the plugin and the fuzz target.
set(HK_X3D_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/hk_x3d.c)
add_library(hk_x3d_core STATIC ${HK_X3D_CORE_SOURCES})
target_include_directories(hk_x3d_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_x3d_core PUBLIC hk_common PkgConfig::HK_LIBXML2 m)
set_target_properties(hk_x3d_core PROPERTIES C_VISIBILITY_PRESET hidden)

hanimkit_add_plugin(hanimkit-x3d SOURCES x3d_plugin.c LIBRARIES hk_x3d_core)

if(HANIMKIT_FUZZ)
  add_subdirectory(fuzz)
endif()
