# modal_bench: the lowest modes of a tet10 rod, stiffx vs CalculiX *FREQUENCY on the same mesh
# (run by hand, see bench/modal/RESULTS.md; not part of ctest).
if(TARGET stiffx_fem AND TARGET nlohmann_json::nlohmann_json)
  add_executable(modal_bench modal_bench.cpp)
  target_link_libraries(modal_bench PRIVATE stiffx::fem nlohmann_json::nlohmann_json)
  stiffx_target_defaults(modal_bench)
endif()
