# DEM benchmarks (never run as tests): figures go to docs/performance.md.
add_executable(bench_dem bench_dem.cpp)
target_link_libraries(bench_dem PRIVATE cosim::dem benchmark::benchmark cosim::options)
