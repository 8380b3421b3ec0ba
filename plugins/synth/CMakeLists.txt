# synth.body: a built-in synthetic CAESAR-like body. The generator is a static library of its own
# so the tests call it without the host.
add_library(hk_synth_core STATIC hk_synth_body.c)
target_include_directories(hk_synth_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_synth_core PUBLIC hk_common m)
set_target_properties(hk_synth_core PROPERTIES C_VISIBILITY_PRESET hidden)
hanimkit_add_plugin(hanimkit_synth SOURCES synth.c LIBRARIES hk_synth_core)
