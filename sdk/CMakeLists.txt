# The public SDK: headers, and the CMake helper that builds a plugin in or out of tree.
add_library(hanimkit_sdk INTERFACE)
add_library(hanimkit::sdk ALIAS hanimkit_sdk)
target_include_directories(hanimkit_sdk INTERFACE
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
set_target_properties(hanimkit_sdk PROPERTIES EXPORT_NAME sdk)

include(HanimkitPlugin)

install(TARGETS hanimkit_sdk EXPORT hanimkitTargets)
install(DIRECTORY include/hanimkit DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(EXPORT hanimkitTargets NAMESPACE hanimkit:: DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/hanimkit")
install(FILES cmake/HanimkitPlugin.cmake cmake/hanimkit_plugin.map
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/hanimkit")

include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/hanimkitConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/hanimkitConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/hanimkit"
  PATH_VARS HANIMKIT_PLUGIN_INSTALL_DIR CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/hanimkitConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hanimkitConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/hanimkitConfigVersion.cmake"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/hanimkit")

file(STRINGS include/hanimkit/hanimkit.h _abi_major REGEX "^#define HK_ABI_MAJOR ")
string(REGEX REPLACE ".* ([0-9]+)$" "\\1" HANIMKIT_ABI_MAJOR "${_abi_major}")
# Relocatable: the prefix is found relative to the .pc file, so --prefix at install time works.
file(RELATIVE_PATH HANIMKIT_PC_TO_PREFIX "/root/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/root")
configure_file(cmake/hanimkit.pc.in "${CMAKE_CURRENT_BINARY_DIR}/hanimkit.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/hanimkit.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
