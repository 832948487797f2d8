# Messaging cost of a coupled step (docs/performance.md, "Coupler"). Run: build/bin/bench_coupler_messaging
add_executable(bench_coupler_messaging bench_messaging.cpp)
target_link_libraries(bench_coupler_messaging PRIVATE cosim::wire benchmark::benchmark cosim::options)
