# buckling_bench: the lowest buckling factors of a tet10 column, stiffx (compute_buckling: one
# CHOLMOD factor of K, Lanczos on the K_G pencil) against one factorization of K and against
# CalculiX *BUCKLE on the same mesh (run by hand, see bench/buckling/RESULTS.md; not in ctest).
if(TARGET stiffx_fem)
  add_executable(buckling_bench buckling_bench.cpp)
  target_link_libraries(buckling_bench PRIVATE stiffx::fem)
  target_include_directories(buckling_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/fem)
  stiffx_target_defaults(buckling_bench)
endif()
