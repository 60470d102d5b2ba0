// Progressive flooding in a fixed ship against closed forms: a box room filling through a bottom opening,
// two box rooms equalising through a pipe; water conserved; openings above every level carry nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "floodline/base/error.hpp"
#include "floodline/compartments/progressive.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "test_compartments.hpp"
#include "test_hulls.hpp"

namespace fc = floodline::compartments;
namespace fh = floodline::hull;

using floodline::testing::box_compartment;

namespace {

constexpr double kG = 9.80665;

struct Rooms {
  fh::Hull hull = floodline::testing::box_barge();  // 100 x 20 x 10 m
  std::vector<fc::Compartment> comps;
  explicit Rooms(const std::vector<fc::CompartmentDefinition>& defs)
      : comps(fc::build_compartments(hull, defs)) {}
};

// Time at which the head of the closed form has fallen to `head`: t = 2S(√H0 − √H)/(Cd·A·√(2g)·c), with
// c = 1 for a room against the sea and c = 1/S1 + 1/S2 over 1/S for two rooms.
double closed_form_time(double s_eff, double h0, double h, double cd, double a) {
  return 2.0 * s_eff * (std::sqrt(h0) - std::sqrt(h)) / (cd * a * std::sqrt(2.0 * kG));
}

// Time when `head(state)` first falls to `target`, linearly interpolated between recorded states.
template <class F>
double time_at_head(const fc::FloodingHistory& h, double target, F head) {
  for (std::size_t k = 1; k < h.states.size(); ++k) {
    const double a = head(h.states[k - 1]), b = head(h.states[k]);
    if (a >= target && b < target)
      return h.states[k - 1].time_s + (a - target) / (a - b) * (h.states[k].time_s - h.states[k - 1].time_s);
  }
  return NAN;
}

}  // namespace

TEST(ProgressiveFlooding, BoxRoomFillsThroughABottomOpeningAsTheClosedForm) {
  // Room 10 x 10 m in plan (S = 100 m²), floor at z = 1; the sea at z = 6 (H0 = 5 m); a 0.05 m² opening at
  // the floor. Backward Euler is first-order: halving dt halves the error, and at dt = 0.05 s the time to
  // reach H = H0/4 is within 5e-4 relative of the closed form.
  Rooms r({box_compartment("R", {45, 55}, {-5, 5}, {1, 10})});
  fc::FloodingNetwork net;
  net.rooms = {0};
  net.openings.push_back({"bottom", -1, 0, 0.05, 0.6, 1.0, 1.0});
  const double exact = closed_form_time(100.0, 5.0, 1.25, 0.6, 0.05);
  auto run = [&](double dt) {
    fc::FixedShipFloodingOptions o;
    o.sea_level_m = 6.0;
    o.duration_s = 1.2 * exact;
    o.dt_s = dt;
    const auto h = fc::flood_fixed_ship(r.comps, net, o);
    EXPECT_TRUE(h.converged) << h.message;
    return time_at_head(h, 1.25, [](const fc::FloodingState& s) { return 6.0 - s.level_m[0]; });
  };
  const double e1 = std::abs(run(0.1) - exact) / exact, e2 = std::abs(run(0.05) - exact) / exact;
  EXPECT_LT(e2, 5e-4);
  EXPECT_NEAR(e1 / e2, 2.0, 0.2);  // first order
}

TEST(ProgressiveFlooding, TwoRoomsEqualiseThroughAPipeAsTheClosedForm) {
  // Rooms of 100 m² and 200 m² joined at the floor by a 0.02 m² pipe; 500 m³ in the first (5 m), none in the
  // second: √Δ(t) = √Δ0 − Cd·A·√(2g)·(1/S1 + 1/S2)·t/2. Water is conserved to 1e-9 relative every step.
  Rooms r(
      {box_compartment("A", {20, 30}, {-5, 5}, {0, 10}), box_compartment("B", {60, 70}, {-10, 10}, {0, 10})});
  fc::FloodingNetwork net;
  net.rooms = {0, 1};
  net.openings.push_back({"pipe", 0, 1, 0.02, 0.7, 0.0, 0.0});
  const double s_eff = 1.0 / (1.0 / 100.0 + 1.0 / 200.0);
  const double exact = closed_form_time(s_eff, 5.0, 5.0 / 9.0, 0.7, 0.02);
  fc::FixedShipFloodingOptions o;
  o.sea_level_m = -1.0;                                               // no sea opening
  o.duration_s = 1.3 * closed_form_time(s_eff, 5.0, 0.0, 0.7, 0.02);  // past full equalisation
  o.dt_s = 0.05;
  const auto h = fc::flood_fixed_ship(r.comps, net, o, {500.0, 0.0});
  ASSERT_TRUE(h.converged) << h.message;
  const double t =
      time_at_head(h, 5.0 / 9.0, [](const fc::FloodingState& s) { return s.level_m[0] - s.level_m[1]; });
  EXPECT_NEAR(t, exact, 5e-4 * exact);
  for (const auto& s : h.states) EXPECT_NEAR(s.water_m3[0] + s.water_m3[1], 500.0, 1e-9 * 500.0);
  // At the end the levels meet at 500/300 m.
  EXPECT_NEAR(h.states.back().level_m[0], 500.0 / 300.0, 1e-3);
  EXPECT_NEAR(h.states.back().level_m[1], 500.0 / 300.0, 1e-3);
}

TEST(ProgressiveFlooding, SeaWaterIsConservedAndAHighOpeningNeverFlows) {
  // Room A fills from the sea through a side door (a 1 x 2 m opening from z = 1 to 3, partly submerged at
  // first) and passes water to B through a pipe at z = 0.5; an opening from B at z = 8, above every level,
  // never flows. Σ water = ∫ sea inflow to 1e-9 relative.
  Rooms r(
      {box_compartment("A", {20, 30}, {-5, 5}, {0, 10}), box_compartment("B", {30, 40}, {-5, 5}, {0, 10})});
  fc::FloodingNetwork net;
  net.rooms = {0, 1};
  net.openings.push_back({"door", -1, 0, 2.0, 0.6, 1.0, 3.0});
  net.openings.push_back({"pipe", 0, 1, 0.01, 0.6, 0.5, 0.5});
  net.openings.push_back({"vent", 1, -1, 1.0, 0.6, 8.0, 8.0});
  fc::FixedShipFloodingOptions o;
  o.sea_level_m = 2.5;
  o.duration_s = 300.0;
  o.dt_s = 0.5;
  const auto h = fc::flood_fixed_ship(r.comps, net, o);
  ASSERT_TRUE(h.converged) << h.message;
  const auto& end = h.states.back();
  EXPECT_NEAR(end.water_m3[0] + end.water_m3[1], h.sea_inflow_m3, 1e-9 * h.sea_inflow_m3);
  for (const auto& s : h.states) EXPECT_EQ(s.flow_m3_per_s[2], 0.0);
  EXPECT_GT(end.water_m3[1], 0.0);
  EXPECT_LE(end.level_m[0], 2.5 + 1e-6);  // never above the sea
}

TEST(ProgressiveFlooding, PartlySubmergedOpeningIntegratesItsHeight) {
  // A 1 m wide opening from z = 0 to 2, upstream level 3, downstream 1: the submerged metre passes
  // √(2g·2) per unit width and area, the free metre ∫₁² √(2g(3 − z)) dz = √(2g)·(2/3)(2^{3/2} − 1).
  const fc::FloodOpening o{"door", 0, 1, 2.0, 1.0, 0.0, 2.0};
  const auto f = fc::opening_flow(o, 3.0, 1.0, kG, 1e-6);
  const double expected = std::sqrt(2 * kG) * (std::sqrt(2.0) + (2.0 / 3.0) * (std::pow(2.0, 1.5) - 1.0));
  EXPECT_NEAR(f.q_m3_per_s, expected, 1e-12 * expected);
  const auto back = fc::opening_flow(o, 1.0, 3.0, kG, 1e-6);  // the other way: the same flow, negative
  EXPECT_NEAR(back.q_m3_per_s, -expected, 1e-12 * expected);
  // Derivatives against central differences, in both directions (the first version had the backward ones'
  // signs wrong: Newton stalled wherever water flowed back).
  auto expect_derivatives = [&](double h_from, double h_to) {
    const double d = 1e-6;
    const auto q = [&](double a, double b) { return fc::opening_flow(o, a, b, kG, 1e-6).q_m3_per_s; };
    const auto f0 = fc::opening_flow(o, h_from, h_to, kG, 1e-6);
    EXPECT_NEAR(f0.dq_dh_from, (q(h_from + d, h_to) - q(h_from - d, h_to)) / (2 * d), 1e-5);
    EXPECT_NEAR(f0.dq_dh_to, (q(h_from, h_to + d) - q(h_from, h_to - d)) / (2 * d), 1e-5);
  };
  expect_derivatives(3.0, 1.0);
  expect_derivatives(1.0, 3.0);
  EXPECT_GT(back.dq_dh_from, 0.0);
  EXPECT_LT(back.dq_dh_to, 0.0);
}

TEST(ProgressiveFlooding, BadNetworksAreInputErrors) {
  Rooms r({box_compartment("A", {20, 30}, {-5, 5}, {0, 10})});
  auto bad = [&](fc::FloodOpening o) {
    fc::FloodingNetwork net;
    net.rooms = {0};
    net.openings = {o};
    EXPECT_THROW(net.validate(r.comps.size()), floodline::InputError) << o.name;
  };
  bad({"no room", -1, 3, 1.0, 0.6, 0, 0});
  bad({"negative area", -1, 0, -1.0, 0.6, 0, 0});
  bad({"cd zero", -1, 0, 1.0, 0.0, 0, 0});
  bad({"cd above one", -1, 0, 1.0, 1.2, 0, 0});
  bad({"upside down", -1, 0, 1.0, 0.6, 2, 1});
  bad({"itself", 0, 0, 1.0, 0.6, 0, 0});
}

TEST(ProgressiveFlooding, LevelsInAShapedRoomMatchItsVolume) {
  // A room in the fine end of a Wigley hull (waterplane area changing with height): every recorded level
  // holds the recorded water, μ·V(h) = W, to 1e-6 relative (the level table is cubic Hermite between exact
  // nodes, 256 per room height).
  const fh::Hull hull = floodline::testing::wigley(61, 31);
  const auto comps = fc::build_compartments(hull, {box_compartment("BOW", {80, 95}, {-10, 10}, {0, 9})});
  fc::FloodingNetwork net;
  net.rooms = {0};
  net.openings.push_back({"hole", -1, 0, 0.2, 0.6, 0.5, 1.5});
  fc::FixedShipFloodingOptions o;
  o.sea_level_m = 6.0;
  o.duration_s = 400.0;
  o.dt_s = 1.0;
  o.record_every = 20;
  const auto h = fc::flood_fixed_ship(comps, net, o);
  ASSERT_TRUE(h.converged) << h.message;
  int checked = 0;
  for (const auto& s : h.states) {
    if (s.water_m3[0] <= 1.0) continue;
    const double v =
        fh::integrate_immersed(comps[0].geometry, Eigen::Vector3d(0, 0, 1), s.level_m[0]).volume_m3;
    EXPECT_NEAR(v, s.water_m3[0], 1e-6 * s.water_m3[0]) << "t " << s.time_s;
    ++checked;
  }
  EXPECT_GT(checked, 5);
  EXPECT_NEAR(h.states.back().water_m3[0], h.sea_inflow_m3, 1e-9 * h.sea_inflow_m3);
}

TEST(ProgressiveFlooding, TrappedAirStopsTheWaterAtBoylesBalance) {
  // An unvented 10 × 10 × 9 m room (floor z = 1) floods through a floor opening from the sea at z = 6. With
  // air compressibility its air, 900 m³ at 101.325 kPa, is compressed until the water depth d balances the
  // sea: d + a·d/(H − d) = 5 m with a = p_a/(ρg) = 10.080 m, H = 9 m, so
  // d = [(H + a + 5) − √((H + a + 5)² − 20H)]/2 = 2.042 m. Without it (or vented) the room fills to the sea.
  Rooms r({box_compartment("R", {45, 55}, {-5, 5}, {1, 10})});
  fc::FloodingNetwork net;
  net.rooms = {0};
  net.unvented = {0};
  net.openings.push_back({"bottom", -1, 0, 0.05, 0.6, 1.0, 1.0});
  fc::FixedShipFloodingOptions o;
  o.sea_level_m = 6.0;
  o.duration_s = 3000;
  o.dt_s = 1.0;
  o.air.compressible = true;
  const fc::FloodingHistory h = fc::flood_fixed_ship(r.comps, net, o);
  ASSERT_TRUE(h.converged) << h.message;
  const double a = 101.325 / (1.025 * kG), H = 9.0, b = H + a + 5.0;
  const double d = 0.5 * (b - std::sqrt(b * b - 20.0 * H));
  EXPECT_NEAR(d, 2.042, 1e-3);
  EXPECT_NEAR(h.states.back().level_m[0], 1.0 + d, 1e-6);
  EXPECT_NEAR(h.states.back().water_m3[0], 100.0 * d, 1e-4);
  EXPECT_NEAR(h.sea_inflow_m3, h.states.back().water_m3[0], 1e-9 * h.states.back().water_m3[0]);
  o.duration_s = 4000;  // vented, the room fills in 3 366 s (the closed form above)
  o.air.compressible = false;
  EXPECT_NEAR(fc::flood_fixed_ship(r.comps, net, o).states.back().level_m[0], 6.0, 1e-6);
  net.unvented.clear();
  o.air.compressible = true;
  EXPECT_NEAR(fc::flood_fixed_ship(r.comps, net, o).states.back().level_m[0], 6.0, 1e-6);
  net.unvented = {3};  // not a room of the network
  EXPECT_THROW(fc::flood_fixed_ship(r.comps, net, o), floodline::InputError);
}
