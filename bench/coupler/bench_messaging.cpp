// Messaging cost per coupled step: encode + decode of the step messages, and the round trip coupler -> solver ->
// coupler over ipc:// and loopback tcp with an echoing solver thread (no solver work), for N particles.
// One coupled step (k = 1) is two such round trips: DEM (loads out, states back) and fluid (states out, loads back).
#include "cosim/wire/channel.hpp"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <thread>
#include <unistd.h>

namespace {

using namespace cosim::wire;

std::vector<ParticleState> states(int n) {
  std::vector<ParticleState> s(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) s[i] = {static_cast<std::uint32_t>(i), {0.001 * i, 0.002 * i}, 0.1 * i, {1e-3, -2e-3}, 0.5};
  return s;
}

StepRequest dem_request(int n) {
  StepRequest r;
  r.step = 1;
  r.time = 0.1;
  r.dt = 1e-5;
  r.loads.assign(static_cast<std::size_t>(n), Load{{1e-3, -2e-3}, 1e-7});
  return r;
}

StepReply dem_reply(int n) {
  StepReply r;
  r.step = 1;
  r.time = 0.1 + 1e-5;
  r.states = states(n);
  const Eigen::Vector2d rest = Eigen::Vector2d::Zero();
  r.walls = {{Wall::bottom, {0.0, 0.1}}, {Wall::left, rest}, {Wall::right, rest}, {Wall::top, rest}};
  return r;
}

void BM_EncodeDecodeDemStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const auto request = dem_request(n);
  const auto reply = dem_reply(n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(decode(encode(request), "bench"));
    benchmark::DoNotOptimize(decode(encode(reply), "bench"));
  }
  state.counters["bytes"] = static_cast<double>(encode(request).size() + encode(reply).size());
}
BENCHMARK(BM_EncodeDecodeDemStep)->Arg(1)->Arg(195)->Arg(2000)->Unit(benchmark::kMicrosecond);

void round_trip(benchmark::State& state, const std::string& endpoint) {
  const int n = static_cast<int>(state.range(0));
  auto solver = Channel::bind(endpoint, "coupler");
  auto coupler = Channel::connect(solver.endpoint(), "solver");
  const auto reply = dem_reply(n);
  std::thread echo([&] {
    for (;;) {
      Message m = solver.receive();
      if (std::holds_alternative<Shutdown>(m)) break;
      solver.send(reply);
    }
  });
  const auto request = dem_request(n);
  for (auto _ : state) {
    coupler.send(request);
    benchmark::DoNotOptimize(coupler.receive_as<StepReply>());
  }
  coupler.send(Shutdown{});
  echo.join();
}

void BM_RoundTripIpc(benchmark::State& state) {
  round_trip(state, "ipc://" + (std::filesystem::temp_directory_path() / ("cosim-bench-" + std::to_string(::getpid()))).string());
}
void BM_RoundTripTcp(benchmark::State& state) { round_trip(state, "tcp://127.0.0.1:*"); }
BENCHMARK(BM_RoundTripIpc)->Arg(1)->Arg(195)->Arg(2000)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_RoundTripTcp)->Arg(195)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
