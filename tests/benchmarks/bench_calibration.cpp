// The reference Ro-Ro ship: the whole Table 5 (8 intact + 176 damaged GMs), and one calibration evaluation
// (a tank's face moved and re-carved, eight load cases resolved again, its eight damage GMs).
#include <benchmark/benchmark.h>

#include "floodline/engine/analysis.hpp"
#include "floodline/engine/calibration.hpp"
#include "floodline/io/calibration_plan.hpp"
#include "floodline/io/ship_file.hpp"

namespace fe = floodline::engine;

namespace {
const fe::Ship& roro() {
  static const fe::Ship s = floodline::io::load_ship(FLOODLINE_EXAMPLES "/ro-ro/ship.yaml");
  return s;
}
}  // namespace

static void BM_RoRoTable5(benchmark::State& state) {
  const fe::Ship& s = roro();
  std::vector<std::string> lcs;
  for (int k = 1; k <= 8; ++k) lcs.push_back("LC" + std::to_string(k));
  for (auto _ : state) benchmark::DoNotOptimize(fe::damage_gm_table(s, fe::DamagedGm::added_weight, lcs));
}
BENCHMARK(BM_RoRoTable5)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_CalibrationEvaluation(benchmark::State& state) {
  const fe::Ship& s = roro();
  const fe::CalibrationPlan plan =
      floodline::io::read_calibration_plan(FLOODLINE_EXAMPLES "/ro-ro/calibration.yaml", s);
  const fe::CalibrationGroup* g = nullptr;
  for (const auto& x : plan.groups)
    if (x.name == "D7 T4B") g = &x;
  std::vector<fe::CalibrationParameter> params;
  std::vector<double> values;
  for (const auto& p : g->parameters) {
    params.push_back(fe::make_parameter(s, p));
    values.push_back(params.back().start);
  }
  std::vector<fe::CalibrationTarget> targets;
  for (const auto& t : g->targets) targets.push_back(fe::make_target(t, plan.damaged_gm));
  int k = 0;
  for (auto _ : state) {
    values[0] = params[0].start + 1e-3 * (++k % 7);  // a new face each time: the tank is carved again
    const fe::Ship trial = fe::apply_parameters(s, params, values);
    benchmark::DoNotOptimize(fe::evaluate_targets(trial, targets));
  }
}
BENCHMARK(BM_CalibrationEvaluation)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
