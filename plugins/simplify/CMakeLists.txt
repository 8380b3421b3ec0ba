# hanimkit-simplify: quadric edge collapse (simplify.qem) and grid clustering (simplify.cluster).
# The algorithm core is a static library shared by the plugin, the tests and the benchmark.
add_library(hk_simplify_core STATIC hk_qem.c hk_cluster.c)
target_include_directories(hk_simplify_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(hk_simplify_core PUBLIC hk_common m)
set_target_properties(hk_simplify_core PROPERTIES C_VISIBILITY_PRESET hidden)
# The collapse loop is arithmetic-bound: -O3 vectorises the quadric sums. errno is never read, so
# sqrt need not keep its error path. Debug builds keep their own flags.
if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hk_simplify_core PRIVATE
                         $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno)
endif()

hanimkit_add_plugin(hanimkit-simplify SOURCES simplify_plugin.c LIBRARIES hk_simplify_core)
