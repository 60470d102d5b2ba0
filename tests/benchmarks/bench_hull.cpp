// Hull-layer benchmarks (issue budgets: one hydrostatics evaluation of a 20 000-triangle hull ≤ 50 µs; one
// free-trim GZ curve 0–80° in 1° steps ≤ 20 ms). Figures and machine: docs/performance.md.
#include <benchmark/benchmark.h>

#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "test_hulls.hpp"

namespace fh = floodline::hull;

namespace {
// Wigley hull with 101 stations x 51 waterlines: 20 600 triangles.
const fh::Hull& hull20k() {
  static const fh::Hull h = floodline::testing::wigley(101, 51);
  return h;
}
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}  // namespace

static void BM_Hydrostatics20k(benchmark::State& state) {
  const fh::Hull& hull = hull20k();
  const double heel = static_cast<double>(state.range(0)) * kDeg;
  for (auto _ : state) benchmark::DoNotOptimize(fh::hydrostatics(hull, {6.25, heel, 0.3}, {}));
  state.counters["triangles"] = static_cast<double>(hull.mesh().triangles.size());
}
BENCHMARK(BM_Hydrostatics20k)->Arg(0)->Arg(30)->Unit(benchmark::kMicrosecond);

static void BM_ImmersedIntegrals20k(benchmark::State& state) {
  const fh::Hull& hull = hull20k();
  const Eigen::Vector3d n = fh::attitude_normal(0.4, 0.01);
  for (auto _ : state) benchmark::DoNotOptimize(fh::integrate_immersed(hull, n, 6.0));
}
BENCHMARK(BM_ImmersedIntegrals20k)->Unit(benchmark::kMicrosecond);

static void BM_Equilibrium20k(benchmark::State& state) {
  const fh::Hull& hull = hull20k();
  const fh::MassProperties m{2847.0, {49.0, 0.1, 4.0}};
  for (auto _ : state) benchmark::DoNotOptimize(fh::solve_equilibrium(hull, m, {}));
}
BENCHMARK(BM_Equilibrium20k)->Unit(benchmark::kMillisecond);

static void BM_GzCurve0to80_20k(benchmark::State& state) {
  const fh::Hull& hull = hull20k();
  const fh::MassProperties m{2847.0, {50.0, 0.0, 4.0}};
  std::vector<double> heels;
  for (int d = 0; d <= 80; ++d) heels.push_back(d * kDeg);
  for (auto _ : state) benchmark::DoNotOptimize(fh::gz_curve(hull, m, heels, {}));
  state.counters["points"] = static_cast<double>(heels.size());
}
BENCHMARK(BM_GzCurve0to80_20k)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
