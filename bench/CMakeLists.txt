# Speed benchmarks (Google Benchmark): build/bench/otec_bench
add_executable(otec_bench bench_ppo.cpp bench_sac.cpp bench_gemm.cpp bench_life.cpp bench_control.cpp)
target_link_libraries(otec_bench PRIVATE otec_core benchmark::benchmark)
target_compile_definitions(otec_bench PRIVATE OTEC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
