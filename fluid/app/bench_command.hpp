// `fluid bench NAME [--level N] [--out FILE.h5] [--json]`: runs one of the standard benchmarks (benchmarks.hpp).
#pragma once

namespace CLI { class App; }

namespace cosim::fluid::app {

void register_bench_command(CLI::App& app);

}  // namespace cosim::fluid::app
