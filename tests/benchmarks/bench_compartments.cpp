// Compartments benchmark (issue budget: flooded equilibrium plus a 0–60° GZ curve for a three-compartment
// damage on a 20 000-triangle hull ≤ 30 ms on one core). Figures: docs/performance.md.
#include <benchmark/benchmark.h>

#include <cmath>
#include <utility>
#include <vector>

#include "floodline/compartments/flooding.hpp"
#include "floodline/compartments/progressive.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/hull/mesh.hpp"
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
    const fc::DamageResult r = fc::flood({s.hull, s.comps, {}, {}}, s.lc, dc, o);
    benchmark::DoNotOptimize(r.gz_max_m);
    if (r.status != fc::DamageStatus::survives) state.SkipWithError(fc::to_string(r.status));
  }
  state.counters["gz_points"] = 61;
}
BENCHMARK(BM_ThreeCompartmentDamage20k)->Unit(benchmark::kMillisecond);

// One kernel call on a carved room, the index's commonest call (25 M of the Ro-Ro's 26 M): the WING tank
// (the Wigley hull ∩ a box: curved shell, two transverse bulkheads, a longitudinal one, deck and tank top),
// 64 planes of 0–40° heel and ±1° trim through its depth in turn, with the flat faces integrated as polygons
// (/0, as the engine does) or as the mesh's triangles (/1).
static void BM_RoomIntegrals(benchmark::State& state) {
  const fh::Hull& room = setup().comps[0].geometry;
  const fh::Hull hull(room.mesh(), room.particulars(),
                      state.range(0) == 0 ? fh::FlatFaces::as_polygons : fh::FlatFaces::as_triangles);
  std::vector<std::pair<Eigen::Vector3d, double>> planes;
  for (int i = 0; i < 64; ++i) {
    const Eigen::Vector3d n = fh::attitude_normal(0.7 * (i % 8) / 8.0, 0.017 * ((i / 8) % 3 - 1));
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : room.mesh().vertices) {
      lo = std::min(lo, n.dot(v));
      hi = std::max(hi, n.dot(v));
    }
    planes.emplace_back(n, lo + (0.1 + 0.8 * (i % 5) / 4.0) * (hi - lo));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& [n, c] = planes[k++ % planes.size()];
    benchmark::DoNotOptimize(fh::integrate_immersed(hull, n, c).volume_m3);
  }
  state.counters["triangles"] = static_cast<double>(room.mesh().triangles.size());
  state.counters["face_edges"] = static_cast<double>(hull.face_edges().size());
}
BENCHMARK(BM_RoomIntegrals)->Arg(0)->Arg(1)->Unit(benchmark::kNanosecond);

// Progressive flooding (issue budget: 1000 rooms, 3000 openings, 1 s of flooding at 0.1 s steps ≤ 1 s on one
// core): a 10 × 10 × 10 block of 2 m box rooms, each joined to its neighbours in x, y and z by 0.05 m²
// openings, the 300 rooms of the bottom layer and the two sides open to the sea through 0.1 m² openings; the
// sea 9 m up.
static void BM_ProgressiveFlooding1000Rooms(benchmark::State& state) {
  std::vector<fc::Compartment> rooms;
  auto index = [](int i, int j, int k) { return (k * 10 + j) * 10 + i; };
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        fh::TriangleMesh m = fh::make_box_mesh(2, 2, 2);
        for (auto& v : m.vertices) v += Eigen::Vector3d(2.0 * i, 2.0 * j - 10.0, 2.0 * k);
        std::string name = "R";
        name += std::to_string(index(i, j, k));
        fc::Compartment c{name,
                          fc::SpaceType::void_space,
                          {1.0, 1.0, 1.0},
                          {},
                          {},
                          8.0,
                          fh::make_hull(std::move(m), {2, 2, 2, 1}, "room")};
        c.region = c.bounds = {{2.0 * i, 2.0 * i + 2}, {2.0 * j - 10, 2.0 * j - 8}, {2.0 * k, 2.0 * k + 2}};
        rooms.push_back(std::move(c));
      }
  fc::FloodingNetwork net;
  for (std::size_t r = 0; r < rooms.size(); ++r) net.rooms.push_back(r);
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        const int r = index(i, j, k);
        const double z = 2.0 * k;
        if (i < 9) net.openings.push_back({"x", r, index(i + 1, j, k), 0.05, 0.6, z, z + 0.5});
        if (j < 9) net.openings.push_back({"y", r, index(i, j + 1, k), 0.05, 0.6, z, z + 0.5});
        if (k < 9) net.openings.push_back({"z", r, index(i, j, k + 1), 0.05, 0.6, z + 2.0, z + 2.0});
        if (k == 0 || j == 0 || j == 9) net.openings.push_back({"sea", -1, r, 0.1, 0.6, z, z});
      }
  fc::FixedShipFloodingOptions o;
  o.sea_level_m = 9.0;
  o.duration_s = 1.0;
  o.dt_s = 0.1;
  state.counters["rooms"] = static_cast<double>(net.rooms.size());
  state.counters["openings"] = static_cast<double>(net.openings.size());
  int iterations = 0;
  for (auto _ : state) {
    const auto h = fc::flood_fixed_ship(rooms, net, o);
    iterations = h.newton_iterations;
    benchmark::DoNotOptimize(h);
  }
  state.counters["newton_iterations"] = iterations;
}
BENCHMARK(BM_ProgressiveFlooding1000Rooms)->Unit(benchmark::kMillisecond)->UseRealTime();

// The ship free to float on the 20 000-triangle Wigley hull: the wing room breached at once floods the hold
// next to it through a 0.5 m² opening at the floor, 0.5 s steps until the flows die out, with the stages.
static void BM_ProgressiveFloatingWigley20k(benchmark::State& state) {
  const Setup& s = setup();
  fc::FloodOpening door{"door", 0, 2, 0.5, 0.6, 1.0, 2.0};
  door.x_m = 55;
  door.y_m = 5;
  const fc::DamageCase d{"WING", {0}};
  const fc::FloodingNetwork net = fc::damage_network(s.comps, d, {door});
  fc::ProgressiveFloodingOptions o;
  o.duration_s = 1200;
  o.dt_s = 0.5;
  double end = 0.0, steps = 0.0;
  for (auto _ : state) {
    const auto p = fc::flood_progressive({s.hull, s.comps, {}, {}}, s.lc, d, net, o);
    end = p.end_time_s;
    steps = static_cast<double>(p.history.states.size() - 1);
    benchmark::DoNotOptimize(p);
  }
  state.counters["flooding_time_s"] = end;
  state.counters["steps"] = steps;
}
BENCHMARK(BM_ProgressiveFloatingWigley20k)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
