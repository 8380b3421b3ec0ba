# Experiments: the statistics against scipy and published tables, and the experiment verb
# end to end (roles, repeats, checks, plots, report.html, the shipped experiments).
hk_add_test(test_exp_stats SOURCES test_stats.c LIBRARIES hanimkit_core)
