# Fluid performance cases (Google Benchmark; never run as tests). Figures: docs/performance.md, section "Fluid".
add_executable(bench_fluid bench_fluid.cpp)
target_link_libraries(bench_fluid PRIVATE cosim::fluid cosim::scenario benchmark::benchmark cosim::options)
target_compile_definitions(bench_fluid PRIVATE COSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bench_fluid PRIVATE "${PROJECT_SOURCE_DIR}/fluid/src")
# The side-by-side comparison with the FreeFEM peer is a script: bench/fluid/compare_freefem.sh BUILD_DIR.
