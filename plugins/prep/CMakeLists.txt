# prep plugin: clean.mesh and orient.landmarks. The algorithm cores are a static library so the
# tests in tests/prep call them directly.
add_library(hk_prep_core STATIC hk_clean.c hk_orient.c)
target_include_directories(hk_prep_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_prep_core PUBLIC hk_common)
set_target_properties(hk_prep_core PROPERTIES C_VISIBILITY_PRESET hidden)

hanimkit_add_plugin(hanimkit-prep SOURCES prep_plugin.c LIBRARIES hk_prep_core)
