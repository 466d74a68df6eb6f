# Beam FE benchmark: assembly, CHOLMOD analyze/factor/solve vs Eigen SimplicialLDLT on the same
# ~1e5-dof system, and the pose-sweep saving of reusing the symbolic analysis.
if(TARGET stiffx_fem)
  add_executable(stiffx_bench_beam beam_bench.cpp)
  target_link_libraries(stiffx_bench_beam PRIVATE stiffx::fem)
  stiffx_target_defaults(stiffx_bench_beam)
endif()
