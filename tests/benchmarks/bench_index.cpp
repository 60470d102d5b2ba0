// The whole SOLAS index of examples/cargo-ship (15 zones, double bottom port and starboard, wing tanks,
// holds, engine room and peaks; every case at ds, dp and dl, free-trim GZ to 60°). Issue budget: ≤ 10 s on
// this 2-core machine. Figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include "floodline/engine/analysis.hpp"
#include "floodline/io/ship_file.hpp"

static void BM_CargoShipIndex(benchmark::State& state) {
  const floodline::engine::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  floodline::regulations::IndexOptions o;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const auto r = floodline::engine::subdivision_index(ship, {}, o);
    state.counters["cases"] = static_cast<double>(r.cases.size());
    state.counters["flooding_calculations"] = r.evaluations;
    benchmark::DoNotOptimize(r.attained_index);
  }
}
BENCHMARK(BM_CargoShipIndex)->Arg(2)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
