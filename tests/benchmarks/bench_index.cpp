// The SOLAS index and design studies. examples/cargo-ship: 15 zones, double bottom port and starboard, wing
// tanks, holds, engine room and peaks; every case at ds, dp and dl, free-trim GZ to 60°. examples/ro-ro: the
// reference study's ship, 1 842 cases, 9 219 flooding calculations, up to 14 partly filled tanks. Budgets
// (#15): Ro-Ro ≤ 5 s, cargo ship ≤ 0.5 s, one incremental re-evaluation after a bulkhead moves ≤ 1 s on this
// 2-core machine. Figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include <optional>

#include "floodline/engine/analysis.hpp"
#include "floodline/engine/study.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/io/ship_file.hpp"

namespace fe = floodline::engine;
namespace fr = floodline::regulations;

// The timed loop of every whole-index benchmark below.
static void time_index(benchmark::State& state, const fe::Ship& ship, const fr::IndexOptions& o) {
  for (auto _ : state) {
    const auto r = fe::subdivision_index(ship, {}, o);
    state.counters["cases"] = static_cast<double>(r.cases.size());
    state.counters["flooding_calculations"] = r.evaluations;
    state.counters["floods_shared"] = r.floods_shared;
    benchmark::DoNotOptimize(r.attained_index);
  }
}

static void BM_CargoShipIndex(benchmark::State& state) {
  const fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  fr::IndexOptions o;
  o.threads = static_cast<int>(state.range(0));
  time_index(state, ship, o);
}
BENCHMARK(BM_CargoShipIndex)->Arg(2)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The cargo ship made a passenger ship (1 000 passengers, 2 500 m² of wind area at 9 m: M_heel/Δ ≈ 0.1 m),
// two threads. Arg 1: the curves stopped once s is capped, s_mom included (IndexOptions::
// stop_gz_curves_at_targets); Arg 0: every curve in full (`index --full-curves`), the same s and A.
static void BM_PassengerShipIndex(benchmark::State& state) {
  fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  ship.info.type = fe::ShipType::passenger;
  fr::SubdivisionData& d = ship.subdivision->data;
  d.type = fe::ShipType::passenger;
  d.persons_n1 = 400;
  d.persons_n2 = 600;
  d.passengers = 1000;
  d.lateral_area_m2 = 2500;
  d.lateral_area_lever_m = 9;
  fr::IndexOptions o;
  o.threads = 2;
  o.stop_gz_curves_at_targets = state.range(0) == 1;
  time_index(state, ship, o);
}
BENCHMARK(BM_PassengerShipIndex)->Arg(1)->Arg(0)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Arg 1: the index as it runs (GZ points screened where only their sign counts); Arg 0: every point
// converged (IndexOptions::screen_gz_points = false), the same figures to the solver's tolerances.
static void BM_RoRoIndex(benchmark::State& state) {
  const fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/ro-ro/ship.yaml");
  fr::IndexOptions o;
  o.threads = 2;
  o.screen_gz_points = state.range(0) == 1;
  time_index(state, ship, o);
}
BENCHMARK(BM_RoRoIndex)->Arg(1)->Arg(0)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// An index whose every flooding calculation is in the cache: what each study point and incremental
// evaluation pays whatever it reuses (placing the compartments, the cases and their levels, the
// fingerprints, the lookups, the sums). Arg 0: the cargo ship; 1: the Ro-Ro. Two threads.
static void BM_CachedIndex(benchmark::State& state) {
  const fe::Ship ship =
      floodline::io::load_ship(state.range(0) == 1 ? FLOODLINE_EXAMPLES "/ro-ro/ship.yaml"
                                                   : FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  fr::FloodingCache cache;
  fr::IndexOptions o;
  o.threads = 2;
  o.cache = &cache;
  fe::subdivision_index(ship, {}, o);  // fills the cache
  time_index(state, ship, o);
  state.counters["reused"] = static_cast<double>(cache.hits()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CachedIndex)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// One call of the integration kernel on the Ro-Ro's own geometry, at the planes its index spends its time on:
// heels 0–16° (the damaged GZ curves run θe to θe + 16°), trims within ±0.5°, offsets across 5–9 m of draft
// amidships. Arg 0: the hull (4 582 triangles of shell off its flat faces); Arg 1: its 94 rooms and tanks in
// turn, each call the next one (the index's 25 M small calls). What a kernel change is measured on first.
static void BM_RoRoKernelCall(benchmark::State& state) {
  static const fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/ro-ro/ship.yaml");
  const double kDeg = 3.14159265358979323846 / 180.0;
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  const double x_mid = ship.hull.particulars().x_reference_m;
  for (int i = 0; i < 64; ++i) {
    const Eigen::Vector3d n =
        floodline::hull::attitude_normal(16.0 * kDeg * (i % 8) / 7.0, 0.5 * kDeg * ((i / 8) % 3 - 1));
    const double draft = 5.0 + 4.0 * (i % 5) / 4.0;
    planes.emplace_back(n, n.dot(Eigen::Vector3d(x_mid, 0.0, draft)));
  }
  const bool rooms = state.range(0) == 1;
  std::size_t k = 0, room = 0;
  for (auto _ : state) {
    const auto& [n, c] = planes[k++ % planes.size()];
    const floodline::hull::Hull& h =
        rooms ? ship.compartments[room++ % ship.compartments.size()].geometry : ship.hull;
    benchmark::DoNotOptimize(floodline::hull::integrate_immersed(h, n, c).volume_m3);
  }
  state.counters["geometries"] = rooms ? static_cast<double>(ship.compartments.size()) : 1.0;
}
BENCHMARK(BM_RoRoKernelCall)->Arg(0)->Arg(1)->Unit(benchmark::kNanosecond);

// One bulkhead of a study moved, the cache warm from the base design: only the flooding calculations whose
// rooms or tanks changed run again. Arg: 0 the cargo ship's x = 120 m bulkhead (holds 10/11, no tank of a
// load case on it), 1 the Ro-Ro's x = 163 m bulkhead (T60 bounds it: 99.4 % full at ds, empty at dp, dl).
static void BM_IncrementalBulkhead(benchmark::State& state) {
  const bool roro = state.range(0) == 1;
  const fe::Ship ship = floodline::io::load_ship(roro ? FLOODLINE_EXAMPLES "/ro-ro/ship.yaml"
                                                      : FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  fe::StudyParameter p;
  p.name = "bhd";
  p.kind = fe::PlaneKind::transverse_bulkhead;
  p.base_m = roro ? 163.0 : 120.0;
  p.lower_m = p.base_m - 3.0;
  p.upper_m = p.base_m + 3.0;
  fr::FloodingCache cache;
  fr::IndexOptions o;
  o.threads = 2;
  fe::evaluate_variant(ship, {p}, {p.base_m}, fe::KeepTanks::fraction, &cache, o);
  double x = p.base_m;
  for (auto _ : state) {
    x += 0.5;  // a new position every iteration: never a full hit
    const fe::StudyPoint pt = fe::evaluate_variant(ship, {p}, {x}, fe::KeepTanks::fraction, &cache, o);
    state.counters["flooding_calculations"] = pt.evaluations;
    state.counters["reused"] = pt.evaluations_reused;
    benchmark::DoNotOptimize(pt.attained_index);
  }
}
BENCHMARK(BM_IncrementalBulkhead)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// Study throughput: a sweep of 8 positions of the cargo ship's x = 120 m bulkhead through one cache.
static void BM_StudyThroughput(benchmark::State& state) {
  const fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  fe::StudyParameter p;
  p.name = "bhd120";
  p.kind = fe::PlaneKind::transverse_bulkhead;
  p.base_m = 120.0;
  p.lower_m = 114.0;
  p.upper_m = 126.0;
  fe::SweepSpec sweep;
  sweep.grid = {{"bhd120", 8}};
  const auto points = fe::sweep_points({p}, sweep);
  fr::IndexOptions o;
  o.threads = 2;
  for (auto _ : state) {
    fr::FloodingCache cache;
    for (const auto& v : points)
      benchmark::DoNotOptimize(
          fe::evaluate_variant(ship, {p}, v, fe::KeepTanks::fraction, &cache, o).attained_index);
    state.counters["points_per_s"] =
        benchmark::Counter(static_cast<double>(points.size()), benchmark::Counter::kIsRate);
  }
}
BENCHMARK(BM_StudyThroughput)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// A sweep as `floodline study` runs it: every point's geometry checked first, then every point's index,
// through one flooding cache. The cargo ship's x = 48 m bulkhead at 4 positions times its tank top (z = 1.5
// m, every double-bottom tank and hold on it) at 3 heights: 12 points. Arg: 0 each variant carved for its
// check and again for its index, 1 through one CarvingCache (what the command does).
static void BM_StudySweep(benchmark::State& state) {
  const fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  fe::StudyParameter bhd, top;
  bhd.name = "bhd48";
  bhd.kind = fe::PlaneKind::transverse_bulkhead;
  bhd.base_m = 48.0;
  bhd.lower_m = 44.0;
  bhd.upper_m = 52.0;
  top.name = "tanktop";
  top.kind = fe::PlaneKind::deck;
  top.base_m = 1.5;
  top.lower_m = 1.2;
  top.upper_m = 1.8;
  const std::vector<fe::StudyParameter> params{bhd, top};
  fe::SweepSpec sweep;
  sweep.grid = {{"bhd48", 4}, {"tanktop", 3}};
  const auto points = fe::sweep_points(params, sweep);
  fr::IndexOptions o;
  o.threads = 2;
  for (auto _ : state) {
    fr::FloodingCache cache;
    std::optional<fe::CarvingCache> carvings;
    if (state.range(0) == 1) carvings.emplace();
    fe::CarvingCache* c = carvings ? &*carvings : nullptr;
    for (const auto& v : points) fe::apply_study(ship, params, v, fe::KeepTanks::fraction, c, o.threads);
    for (const auto& v : points)
      benchmark::DoNotOptimize(
          fe::evaluate_variant(ship, params, v, fe::KeepTanks::fraction, &cache, o, c).attained_index);
    state.counters["points"] = static_cast<double>(points.size());
    state.counters["points_per_s"] =
        benchmark::Counter(static_cast<double>(points.size()), benchmark::Counter::kIsRate);
  }
}
BENCHMARK(BM_StudySweep)->Arg(0)->Arg(1)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
