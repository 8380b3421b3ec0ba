# hanimkit-holefill: holefill.liepa, holefill.volumetric, colour.transfer. The algorithm core
# is a static library shared by the plugin, the tests and the benchmark. Sparse solves go
# through plugins/common/hk_sparse (SuiteSparse CHOLMOD), so without CHOLMOD it is skipped.
if(NOT TARGET hk_sparse)
  message(STATUS "hanimkit-holefill skipped: it needs SuiteSparse CHOLMOD (hk_sparse)")
  return()
endif()

add_library(hk_holefill_core STATIC hk_hf_util.c hk_liepa.c hk_fair.c hk_volfill.c hk_colour.c)
target_include_directories(hk_holefill_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_holefill_core PUBLIC hk_sparse hk_common m)
set_target_properties(hk_holefill_core PROPERTIES C_VISIBILITY_PRESET hidden)

hanimkit_add_plugin(hanimkit-holefill SOURCES holefill_plugin.c
                    LIBRARIES hk_holefill_core hk_common)
