// Progressive flooding with the ship free to float (box barge L 100, B 20, D 10 m at T 5 m, KG 6 m): the end
// state is the static flooded equilibrium, water is conserved, a cross-flooding duct equalises a wing-tank
// damage, a door gives way at its head, and bad networks are input errors.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "floodline/base/error.hpp"
#include "floodline/compartments/flooding.hpp"
#include "floodline/compartments/progressive.hpp"
#include "test_compartments.hpp"
#include "test_hulls.hpp"

namespace fc = floodline::compartments;
namespace fh = floodline::hull;

using floodline::testing::box_compartment;

namespace {

constexpr double kG = 9.80665, kDeg = 3.14159265358979323846 / 180.0;

fc::LoadingCondition barge_load() {
  fc::LoadingCondition lc;
  lc.name = "LC";
  lc.items.push_back({"barge", 10250.0, {50.0, 0.0, 6.0}});
  return lc;
}

struct Barge {
  fh::Hull hull = floodline::testing::box_barge();
  std::vector<fc::Compartment> comps;
  explicit Barge(const std::vector<fc::CompartmentDefinition>& defs)
      : comps(fc::build_compartments(hull, defs)) {}
  fc::ProgressiveFlooding run(const fc::DamageCase& d, const std::vector<fc::FloodOpening>& openings,
                              fc::Breach breach, fc::ProgressiveFloodingOptions o = {}) {
    const fc::FloodingNetwork net = fc::damage_network(comps, d, openings, breach);
    return fc::flood_progressive({hull, comps, {}, {}}, barge_load(), d, net, o);
  }
  fc::DamageResult stat(const std::vector<std::size_t>& set) {
    return fc::flood({hull, comps, {}, {}}, barge_load(), {"static", set});
  }
};

// The floating positions of two results agree: plane offset and angles (times L) within tol metres.
void expect_same_position(const fh::Equilibrium& a, const fh::Equilibrium& b, double tol_m) {
  EXPECT_NEAR(a.attitude.offset_m, b.attitude.offset_m, tol_m);
  EXPECT_NEAR(a.attitude.heel_rad * 100, b.attitude.heel_rad * 100, tol_m);
  EXPECT_NEAR(a.attitude.trim_angle_rad * 100, b.attitude.trim_angle_rad * 100, tol_m);
}

double total(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0);
}

}  // namespace

TEST(ProgressiveFloating, SideRoomThroughABreachEndsAtTheStaticEquilibrium) {
  // A wing room (x 40–60, y 4–10) floods through a 0.5 m² breach slot in the shell. The ship heels to
  // starboard as it fills. Once the flow dies out (below 1e-6 m³/s, a head difference of ~1e-12 m) the room's
  // level is the sea's, so the floating position is the lost-buoyancy equilibrium of flood(): to 1e-7 m.
  Barge b({box_compartment("W", {40, 60}, {4, 10}, {0, 10})});
  fc::ProgressiveFloodingOptions o;
  o.duration_s = 1200;
  o.dt_s = 1.0;
  const fc::ProgressiveFlooding p = b.run({"D", {0}}, {}, {0.5, 0.6}, o);
  ASSERT_EQ(p.status, fc::ProgressiveStatus::settled) << p.message;
  const fc::DamageResult s = b.stat({0});
  ASSERT_EQ(s.status, fc::DamageStatus::survives);
  ASSERT_GE(p.stages.size(), 2u);
  const fc::ProgressiveStage& fin = p.stages.back();
  EXPECT_EQ(fin.label, "final");
  ASSERT_EQ(fin.result.status, fc::DamageStatus::survives) << fin.result.message;
  expect_same_position(fin.result.equilibrium, s.equilibrium, 1e-7);
  EXPECT_NEAR(fin.water_m3[0] * 1.025, s.flood_water_t, 1e-4);
  EXPECT_GT(std::abs(s.equilibrium.attitude.heel_rad), 1 * kDeg);
  // Water is conserved: what came in through the breach is what the room holds, each step to 1e-9.
  EXPECT_NEAR(p.history.sea_inflow_m3, fin.water_m3[0], 1e-9 * fin.water_m3[0]);
  // The heel grows monotonically with the water (a single room), always to the room's side.
  for (std::size_t k = 1; k < p.history.states.size(); ++k) {
    const auto& a = p.history.states[k - 1].attitude;
    const auto& c = p.history.states[k].attitude;
    EXPECT_GE(std::abs(c.heel_rad), std::abs(a.heel_rad) - 1e-12);
    EXPECT_GE(c.heel_rad * s.equilibrium.attitude.heel_rad, 0.0);
  }
  for (std::size_t k = 0; k + 1 < p.stages.size(); ++k) {
    EXPECT_LT(p.stages[k].time_s, fin.time_s);
    EXPECT_LT(total(p.stages[k].water_m3), fin.water_m3[0]);
  }
}

TEST(ProgressiveFloating, ANeighbourFloodedThroughADoorwayEndsAtTheStaticEquilibriumOfBoth) {
  // The breached room (open to the sea at once) passes water through a 1 m² doorway (0.5 × 2 m) at its floor
  // into the room aft of it: the end state is flood() of both rooms.
  Barge b({box_compartment("A", {40, 60}, {-10, 10}, {0, 10}),
           box_compartment("B", {30, 40}, {-10, 10}, {0, 10})});
  fc::FloodOpening door{"doorway", 0, 1, 1.0, 0.6, 0.0, 2.0};
  door.x_m = 40;
  fc::ProgressiveFloodingOptions o;
  o.duration_s = 3000;
  o.dt_s = 2.0;
  const fc::ProgressiveFlooding p = b.run({"D", {0}}, {door}, {}, o);
  ASSERT_EQ(p.status, fc::ProgressiveStatus::settled) << p.message;
  ASSERT_EQ(p.network.rooms.size(), 1u);
  ASSERT_EQ(p.network.open_to_sea.size(), 1u);
  const fc::DamageResult both = b.stat({0, 1}), first = b.stat({0});
  expect_same_position(p.stages.back().result.equilibrium, both.equilibrium, 1e-7);
  EXPECT_LT(p.stages.back().water_m3[0], b.comps[1].volume_m3);  // B is not full: its level is the sea's
  // The stage before the doorway carries water is flood() of the breached room alone.
  EXPECT_EQ(p.stages.front().label, "before flooding through openings");
  expect_same_position(p.stages.front().result.equilibrium, first.equilibrium, 1e-9);
}

TEST(ProgressiveFloating, CrossFloodingDuctEqualisesAWingTankDamage) {
  // Starboard wing tank breached (at once); a 0.1 m² duct at the floor to the port wing tank. The ship heels
  // to starboard, then rights itself as the port tank fills: the final is flood() of both tanks (upright),
  // the stage before cross-flooding flood() of the starboard one; the duct's equalisation time is reported.
  Barge b({box_compartment("WS", {40, 60}, {6, 10}, {0, 10}),
           box_compartment("WP", {40, 60}, {-10, -6}, {0, 10})});
  fc::FloodOpening duct{"duct", 0, 1, 0.1, 0.8, 0.0, 0.0, fc::FloodOpeningKind::cross_flooding, 50.0, 0.0};
  fc::ProgressiveFloodingOptions o;
  o.duration_s = 3000;
  o.dt_s = 1.0;
  const fc::ProgressiveFlooding p = b.run({"D", {0}}, {duct}, {}, o);
  ASSERT_EQ(p.status, fc::ProgressiveStatus::settled) << p.message;
  ASSERT_TRUE(p.has_cross_flooding);
  ASSERT_TRUE(p.equalisation_time_s.has_value());
  const fc::DamageResult both = b.stat({0, 1}), one = b.stat({0});
  expect_same_position(p.stages.back().result.equilibrium, both.equilibrium, 1e-7);
  EXPECT_NEAR(p.stages.back().result.equilibrium.attitude.heel_rad, 0.0, 1e-9);
  expect_same_position(p.stages.front().result.equilibrium, one.equilibrium, 1e-9);
  EXPECT_GT(std::abs(one.equilibrium.attitude.heel_rad), 2 * kDeg);
  // The largest heel is the stage before cross-flooding: t = 0.
  EXPECT_NEAR(p.stages.front().result.equilibrium.attitude.heel_rad, one.equilibrium.attitude.heel_rad, 1e-9);
  EXPECT_GT(*p.equalisation_time_s, 0.0);
  EXPECT_LT(*p.equalisation_time_s, o.duration_s);
}

TEST(ProgressiveFloating, FixedShipDoorGivesWayAtItsHead) {
  // Room A (10 × 10 m, floor z = 1) fills from the sea (z = 6) through a 0.05 m² floor opening; a door at
  // A's floor into room B gives way at 2 m of head: when A's level reaches z = 3, at the closed-form time
  // t = 2S(√5 − √3)/(Cd·A·√(2g)) (within one step); B is dry until then.
  fh::Hull hull = floodline::testing::box_barge();
  const auto comps = fc::build_compartments(hull, {box_compartment("A", {45, 55}, {-5, 5}, {1, 10}),
                                                   box_compartment("B", {35, 45}, {-5, 5}, {1, 10})});
  fc::FloodingNetwork net;
  net.rooms = {0, 1};
  net.openings.push_back({"bottom", -1, 0, 0.05, 0.6, 1.0, 1.0});
  fc::FloodOpening door{"door", 0, 1, 0.5, 0.6, 1.0, 3.0, fc::FloodOpeningKind::door};
  door.collapse_head_m = 2.0;
  net.openings.push_back(door);
  fc::FixedShipFloodingOptions o;
  o.sea_level_m = 6.0;
  o.duration_s = 1000;
  o.dt_s = 0.1;
  const fc::FloodingHistory h = fc::flood_fixed_ship(comps, net, o);
  ASSERT_TRUE(h.converged) << h.message;
  ASSERT_EQ(h.events.size(), 1u);
  EXPECT_EQ(h.events[0].opening, "door");
  const double exact = 2.0 * 100.0 * (std::sqrt(5.0) - std::sqrt(3.0)) / (0.6 * 0.05 * std::sqrt(2.0 * kG));
  EXPECT_NEAR(h.events[0].time_s, exact, 0.1 + 1e-3 * exact);
  for (const auto& s : h.states)
    if (s.time_s < h.events[0].time_s) {
      EXPECT_EQ(s.water_m3[1], 0.0);
    }
  EXPECT_GT(h.states.back().water_m3[1], 1.0);
}

TEST(ProgressiveFloating, BadNetworksAreInputErrors) {
  Barge b({box_compartment("A", {40, 60}, {-10, 10}, {0, 10}),
           box_compartment("B", {20, 40}, {-10, 10}, {0, 10})});
  fc::FloodOpening door{"weak door", 0, 1, 0.3, 0.6, 0.0, 2.0, fc::FloodOpeningKind::door};
  EXPECT_THROW(b.run({"D", {0}}, {door}, {}), floodline::InputError);  // no collapse head
  fc::FloodOpening unknown{"to nowhere", 0, 7, 0.3, 0.6, 0.0, 2.0};
  EXPECT_THROW(b.run({"D", {0}}, {unknown}, {}), floodline::InputError);
  fc::FloodingNetwork twice;
  twice.rooms = {1};
  twice.open_to_sea = {1};
  EXPECT_THROW(twice.validate(2), floodline::InputError);
  // A room reached through openings must be dry: B holding liquid is refused, naming it.
  fc::LoadingCondition lc = barge_load();
  lc.tanks.push_back({1, 100.0, 1.0});
  fc::FloodOpening open{"doorway", 0, 1, 0.3, 0.6, 0.0, 2.0};
  const fc::FloodingNetwork net = fc::damage_network(b.comps, {"D", {0}}, {open}, {});
  try {
    fc::flood_progressive({b.hull, b.comps, {}, {}}, lc, {"D", {0}}, net, {});
    FAIL() << "expected an InputError";
  } catch (const floodline::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'B'"), std::string::npos) << e.what();
  }
  fc::ProgressiveFloodingOptions bad;
  bad.stage_fractions = {1.5};
  EXPECT_THROW(b.run({"D", {0}}, {}, {}, bad), floodline::InputError);
}

TEST(ProgressiveFloating, AHeelPastTheDeckEdgeIsFollowed) {
  // KG 8.5 m: the breached starboard wing tank heels the barge 23° (the deck edge is at 25°); the door to the
  // hold gives way at once (8 m of head at its low corner) and the hold's free surface heels her further,
  // past 29° (after the duct's inflow to the high side rights her by 0.02° in the first second). The
  // equilibrium solver's free Newton from upright fails on these stages; it now walks the GZ
  // curve from upright to the stable crossing. (Before, the run stopped at t = 3 s with no floating
  // position.) The run follows the heel for more than 30 s, the heel growing every step.
  Barge b({box_compartment("WS", {40, 60}, {6, 10}, {0, 10}),
           box_compartment("WP", {40, 60}, {-10, -6}, {0, 10}),
           box_compartment("HOLD", {20, 40}, {-10, 10}, {0, 10})});
  fc::FloodOpening duct{"duct", 0, 1, 0.3, 0.816, 0.2, 0.2, fc::FloodOpeningKind::cross_flooding, 50.0};
  fc::FloodOpening door{"door", 0, 2, 2.0, 0.6, 0.0, 2.0, fc::FloodOpeningKind::door, 40.0, 8.0};
  door.collapse_head_m = 8.0;
  fc::LoadingCondition lc = barge_load();
  lc.items[0].centre_m.z() = 8.5;
  const fc::DamageCase d{"D", {0}};
  const fc::FloodingNetwork net = fc::damage_network(b.comps, d, {duct, door});
  fc::ProgressiveFloodingOptions o;
  o.duration_s = 60;
  const fc::ProgressiveFlooding p = fc::flood_progressive({b.hull, b.comps, {}, {}}, lc, d, net, o);
  ASSERT_EQ(p.history.events.size(), 1u);
  EXPECT_EQ(p.history.events[0].opening, "door");
  EXPECT_GT(p.end_time_s, 30.0) << p.message;
  const auto& states = p.history.states;
  EXPECT_NEAR(std::abs(states.front().attitude.heel_rad), 23.07 * kDeg, 0.01 * kDeg);
  EXPECT_GT(std::abs(states.back().attitude.heel_rad), 29 * kDeg);
  // After the first seconds (the duct's inflow to the high side rights her slightly) the heel only grows.
  for (std::size_t k = 1; k < states.size(); ++k)
    if (states[k].time_s > 5.0) {
      EXPECT_GE(std::abs(states[k].attitude.heel_rad), std::abs(states[k - 1].attitude.heel_rad) - 1e-9);
    }
}

TEST(ProgressiveFloating, ARunStopsAtTheFirstBalanceTheShipCannotFloatAt) {
  // The forward 40 m (μ 0.95) flood through a 2 m² hole in the shell. The barge trims by the head; at 735 s
  // the balance has gone unstable in heel (GM −0.12 m at 10° by the head, the deck forward under water): the
  // run ends there, a capsize. (Before, a balance with GM < 0 was taken as a floating position, and the
  // run ran on to 745 s and ended as not_converged.) Every state of the history is one the ship floats at.
  Barge b({box_compartment("F", {60, 100}, {-10, 10}, {0, 10}, 0.95)});
  const fc::DamageCase d{"D", {0}};
  fc::ProgressiveFloodingOptions o;
  o.duration_s = 3000;
  o.dt_s = 5;
  const fc::ProgressiveFlooding p = b.run(d, {}, fc::Breach{2.0, 0.6}, o);
  ASSERT_EQ(p.status, fc::ProgressiveStatus::capsizes) << p.message;
  EXPECT_NEAR(p.end_time_s, 735.0, 1e-9);
  const fc::DamageResult& last = p.stages.back().result;
  EXPECT_EQ(last.status, fc::DamageStatus::capsizes);
  ASSERT_EQ(last.equilibrium.status, fh::EquilibriumStatus::converged);
  EXPECT_LT(last.equilibrium.gm_m, 0.0);
  EXPECT_NE(p.message.find("has GM"), std::string::npos) << p.message;
  for (const fc::FloodingState& st : p.history.states) {
    const fc::DamageResult r =
        fc::flood_stage({b.hull, b.comps, {}, {}}, barge_load(), d, {{0, false, st.water_m3[0]}});
    EXPECT_TRUE(fc::holds_floating_position(r.equilibrium)) << st.time_s << " s: " << r.message;
  }
}

TEST(ProgressiveFloating, AStageUnstableInTrimEverywhereFoundersByThatEnd) {
  // 5 000 m³ held in the forward 40 m (KG 6 m): held upright, the trimming moment takes the barge further by
  // the head at every trim from level to 89°, and the solver finds no balance (it reported no_equilibrium
  // before). Mirrored aft, by the stern.
  for (const bool forward : {true, false}) {
    Barge b({box_compartment("END", forward ? std::array<double, 2>{60, 100} : std::array<double, 2>{0, 40},
                             {-10, 10}, {0, 10}, 0.95)});
    const fc::DamageResult r =
        fc::flood_stage({b.hull, b.comps, {}, {}}, barge_load(), {"D", {0}}, {{0, false, 5000.0}});
    EXPECT_EQ(r.status, fc::DamageStatus::capsizes) << r.message;
    const std::string end = forward ? "head" : "stern";
    EXPECT_NE(r.message.find("no stable trim between level and 90° by the " + end), std::string::npos)
        << r.message;
    EXPECT_NE(r.message.find("founders by the " + end), std::string::npos) << r.message;
    // 3 000 m³ there leaves a balance at a few degrees by that end.
    const fc::DamageResult ok =
        fc::flood_stage({b.hull, b.comps, {}, {}}, barge_load(), {"D", {0}}, {{0, false, 3000.0}});
    EXPECT_EQ(ok.status, fc::DamageStatus::survives) << ok.message;
    EXPECT_GT((forward ? -1 : 1) * ok.equilibrium.attitude.trim_angle_rad, 0.0);  // negative: by the head
  }
}

TEST(ProgressiveFloating, AShipThatHeelsOverFromUprightCapsizesToThatSide) {
  // Water held in a wing along the whole barge, |y| 4–10 m: 5 000 m³ heel it over (GZ upright −2.33 m, and
  // still −0.66 m at 81°: more than the barge's own GZ gives back at any heel short of 90°); 1 000 m³ leave a
  // balance at a few degrees to that side. Wing to starboard (y < 0) and to port. The barge's level trim is
  // stable, so the walk starts there: trim 0.
  const fh::Environment env;
  for (const double side : {1.0, -1.0}) {  // +1: the wing to starboard
    const std::array<double, 2> y = side > 0 ? std::array<double, 2>{-10, -4} : std::array<double, 2>{4, 10};
    Barge b({box_compartment("WING", {0, 100}, y, {0, 10}, 0.95)});
    const fh::FloatingBody heavy =
        fc::stage_body(b.hull, b.comps, barge_load(), {{0, false, 5000.0}}, env, {});
    const fc::UprightCapsize c = fc::capsizes_from_upright(heavy, env);
    EXPECT_EQ(c.to, static_cast<int>(side));
    ASSERT_EQ(c.upright.status, fh::EquilibriumStatus::converged);
    EXPECT_EQ(c.upright.heel_rad, 0.0);
    // The level trim (the barge is symmetric fore and aft), where GZ heels it towards the wing.
    EXPECT_NEAR(c.upright.attitude.trim_angle_rad, 0.0, 1e-9);
    EXPECT_LT(side * c.upright.gz_m, -1.0);
    // Held at every heel on that side, GZ heels it further (what the verdict reads, at 5° steps here).
    for (int deg = 5; deg <= 85; deg += 5)
      EXPECT_LT(side * fh::gz_at_heel(heavy, side * deg * kDeg, env).gz_m, 0.0) << deg;
    // flood_stage tells the same ship capsizes (by whichever scan decides it first).
    const fc::DamageResult r =
        fc::flood_stage({b.hull, b.comps, {}, {}}, barge_load(), {"D", {0}}, {{0, false, 5000.0}});
    EXPECT_EQ(r.status, fc::DamageStatus::capsizes) << r.message;

    const fh::FloatingBody light =
        fc::stage_body(b.hull, b.comps, barge_load(), {{0, false, 1000.0}}, env, {});
    EXPECT_EQ(fc::capsizes_from_upright(light, env).to, 0);
    const fc::DamageResult ok =
        fc::flood_stage({b.hull, b.comps, {}, {}}, barge_load(), {"D", {0}}, {{0, false, 1000.0}});
    ASSERT_EQ(ok.status, fc::DamageStatus::survives) << ok.message;
    EXPECT_GT(side * ok.equilibrium.attitude.heel_rad, 1 * kDeg);  // heeled towards the wing
  }
  // No stable trim upright (the pitchpole case above): not this verdict's to give.
  Barge fwd({box_compartment("END", {60, 100}, {-10, 10}, {0, 10}, 0.95)});
  EXPECT_EQ(fc::capsizes_from_upright(
                fc::stage_body(fwd.hull, fwd.comps, barge_load(), {{0, false, 5000.0}}, env, {}), env)
                .to,
            0);
}
