add_executable(stiffx_bench_sweep sweep_bench.cpp)
target_link_libraries(stiffx_bench_sweep PRIVATE stiffx::crossval)
stiffx_target_defaults(stiffx_bench_sweep)
target_compile_definitions(stiffx_bench_sweep PRIVATE STIFFX_SOURCE_DIR="${STIFFX_ROOT}")
