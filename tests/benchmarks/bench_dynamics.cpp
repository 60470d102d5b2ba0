// Roll-dynamics benchmarks. Issue budget: a 1000 × 1000 Ince–Strutt chart in ≤ 5 s on this 2-core machine.
#include <benchmark/benchmark.h>

#include "floodline/engine/dynamics/floquet.hpp"

namespace dyn = floodline::engine::dynamics;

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

BENCHMARK_MAIN();
