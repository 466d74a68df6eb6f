# solid_bench: stiffx vs CalculiX on the same tet10 rod meshes (run by hand through
# bench/solid/run_bench.sh; not part of ctest).
if(TARGET stiffx_fem AND TARGET stiffx_meshes AND TARGET nlohmann_json::nlohmann_json)
  add_executable(solid_bench solid_bench.cpp)
  target_link_libraries(solid_bench PRIVATE stiffx::fem stiffx::meshes nlohmann_json::nlohmann_json)
  stiffx_target_defaults(solid_bench)
endif()
if(TARGET nlohmann_json::nlohmann_json)
  add_executable(solid_bench_summary solid_bench_summary.cpp)
  target_link_libraries(solid_bench_summary PRIVATE nlohmann_json::nlohmann_json)
  stiffx_target_defaults(solid_bench_summary)
endif()
