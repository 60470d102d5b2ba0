// Roll-dynamics benchmarks. Issue budget: a 1000 × 1000 Ince–Strutt chart in ≤ 5 s on this 2-core machine.
#include <benchmark/benchmark.h>

#include "floodline/dynamics/floquet.hpp"
#include "floodline/dynamics/nonlinear.hpp"

namespace dyn = floodline::dynamics;

static void BM_InceStrutt1000x1000(benchmark::State& state) {
  dyn::ChartGrid g;
  g.alpha_min = 0;
  g.alpha_max = 2;
  g.gamma_min = 0;
  g.gamma_max = 2;
  g.alpha_points = g.gamma_points = static_cast<int>(state.range(0));
  g.mu = 0.1;
  g.threads = 2;
  for (auto _ : state) benchmark::DoNotOptimize(dyn::ince_strutt_chart(g).max_modulus.data());
  state.counters["points"] = static_cast<double>(g.alpha_points) * g.gamma_points;
}
BENCHMARK(BM_InceStrutt1000x1000)->Arg(1000)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_InceStrutt1000x1000)->Arg(100)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_Floquet(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(dyn::floquet({0.25, 0.1, 0.01}).max_modulus);
}
BENCHMARK(BM_Floquet)->Unit(benchmark::kMicrosecond);

// Issue budget: a 500 × 500 safe basin, 16 periods × 100 RK4 steps each, ≤ 3 s on 2 cores.
static void BM_SafeBasin(benchmark::State& state) {
  dyn::RollModel m = dyn::softening_cubic(1.0, 1.0, 0.1);
  m.forcing = 0.15;
  m.frequency = 0.85;
  dyn::BasinGrid g;
  g.phi_min = -1.0;
  g.phi_max = 1.0;
  g.rate_min = -0.8;
  g.rate_max = 0.8;
  g.phi_points = g.rate_points = static_cast<int>(state.range(0));
  g.periods = 16;
  g.steps_per_period = 100;
  g.threads = 2;
  double fraction = 0;
  for (auto _ : state) fraction = dyn::safe_basin(m, g).safe_fraction;
  state.counters["safe_fraction"] = fraction;
}
BENCHMARK(BM_SafeBasin)->Arg(500)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_SafeBasin)->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
