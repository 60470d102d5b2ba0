// Compartments benchmark (issue budget: flooded equilibrium plus a 0–60° GZ curve for a three-compartment
// damage on a 20 000-triangle hull ≤ 30 ms on one core). Figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include "floodline/compartments/flooding.hpp"
#include "test_hulls.hpp"

namespace fc = floodline::compartments;
namespace fh = floodline::hull;

namespace {
struct Setup {
  fh::Hull hull = floodline::testing::wigley(101, 51);
  std::vector<fc::Compartment> comps;
  fc::LoadingCondition lc;
  Setup() {
    std::vector<fc::CompartmentDefinition> defs;
    auto add = [&](const char* name, double x0, double x1, double y0, double y1, double z0, double z1) {
      fc::CompartmentDefinition d;
      d.name = name;
      d.region = {{x0, x1}, {y0, y1}, {z0, z1}};
      d.type = fc::SpaceType::void_space;
      defs.push_back(d);
    };
    add("WING", 40, 55, 2.0, 10, 0, 10);    // port wing tank
    add("DB", 40, 55, -10, 10, 0, 0.8);     // double bottom below it
    add("HOLD", 55, 65, -10, 10, 0.8, 10);  // the next hold
    comps = fc::build_compartments(hull, defs);
    lc.items.push_back({"ship", 2400.0, {50.0, 0.0, 3.6}});
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}
}  // namespace

static void BM_ThreeCompartmentDamage20k(benchmark::State& state) {
  const Setup& s = setup();
  const fc::DamageCase dc{"D", {0, 1, 2}};
  fc::FloodingOptions o;
  o.gz_step_deg = 1.0;
  o.gz_extent_deg = 60.0;
  for (auto _ : state) {
    const fc::DamageResult r = fc::flood(s.hull, s.comps, s.lc, dc, {}, {}, o);
    benchmark::DoNotOptimize(r.gz_max_m);
    if (r.status != fc::DamageStatus::survives) state.SkipWithError(fc::to_string(r.status));
  }
  state.counters["gz_points"] = 61;
}
BENCHMARK(BM_ThreeCompartmentDamage20k)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
