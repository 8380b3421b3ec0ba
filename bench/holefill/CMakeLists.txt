# Hole-filling benchmark: holefill.liepa's core against CGAL's triangulate_refine_and_fair_hole
# on holes cut into the shared clean.ply surfaces (and their Loop subdivision), plus a
# whole-body run on scan.ply after the clean.mesh core. Built only when CGAL (libcgal-dev) is
# found.
find_package(CGAL QUIET)
find_package(Eigen3 3.2 QUIET NO_MODULE)
if(CGAL_FOUND AND TARGET Eigen3::Eigen AND TARGET hk_holefill_core AND TARGET hk_io_core
   AND TARGET hk_prep_core)
  enable_language(CXX)
  add_executable(bench_holefill bench_holefill.cpp)
  set_target_properties(bench_holefill PROPERTIES CXX_STANDARD 17)
  target_compile_definitions(bench_holefill PRIVATE CGAL_EIGEN3_ENABLED)
  target_link_libraries(bench_holefill PRIVATE CGAL::CGAL Eigen3::Eigen hk_holefill_core
                        hk_io_core hk_prep_core hk_common)
endif()
