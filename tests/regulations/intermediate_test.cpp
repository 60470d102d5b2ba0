// Intermediate stages (SOLAS II-1/7-2.2) and cross-flooding (MSC.362(92)): the equalisation formula by hand
// and against a simulated duct, s_intermediate over a run's stages, and the 10-minute limit.
#include <gtest/gtest.h>

#include <cmath>

#include "floodline/base/error.hpp"
#include "floodline/regulations/intermediate.hpp"
#include "test_compartments.hpp"
#include "test_hulls.hpp"

namespace fc = floodline::compartments;
namespace fr = floodline::regulations;
using fr::ShipType;

using floodline::testing::box_compartment;

namespace {
constexpr double kG = 9.80665, kDeg = 3.14159265358979323846 / 180.0;

// A stage whose result survives with the given heel (deg), GZmax (m) and range (deg).
fc::ProgressiveStage stage(double heel_deg, double gz_max, double range_deg) {
  fc::ProgressiveStage s;
  s.label = "test";
  s.result.status = fc::DamageStatus::survives;
  s.result.equilibrium.attitude.heel_rad = heel_deg * kDeg;
  s.result.gz_max_m = gz_max;
  s.result.range_rad = range_deg * kDeg;
  return s;
}
}  // namespace

TEST(CrossFlooding, ReductionFactorAndTimeByHand) {
  EXPECT_DOUBLE_EQ(fr::cross_flooding_reduction_factor(4.0), 0.5);
  EXPECT_DOUBLE_EQ(fr::cross_flooding_reduction_factor(0.5), 1.0);  // F is not taken above 1
  // W = 100 m³, S = 0.1 m², F = 0.5, h_i = 4 m: 2·100/(0.05·√(78.4532)) = 451.60 s; with h_f = 1 m the
  // factor (1 − ½)/(1 − ¼) = ⅔ gives 301.07 s.
  EXPECT_NEAR(fr::cross_flooding_time_s(100, 0.1, 0.5, 4, 0), 451.60, 0.01);
  EXPECT_NEAR(fr::cross_flooding_time_s(100, 0.1, 0.5, 4, 1), 301.07, 0.01);
  // h_f → h_i: the limit W/(S·F·√(2g·h_i)), a constant head.
  EXPECT_NEAR(fr::cross_flooding_time_s(100, 0.1, 0.5, 4, 4 - 1e-9), 225.80, 0.01);
  EXPECT_THROW(fr::cross_flooding_reduction_factor(0.0), floodline::InputError);
  EXPECT_THROW(fr::cross_flooding_time_s(100, 0.1, 0.5, 4, 5), floodline::InputError);
  EXPECT_THROW(fr::cross_flooding_time_s(0, 0.1, 0.5, 4, 0), floodline::InputError);
}

TEST(CrossFlooding, FormulaMatchesASimulatedDuctBetweenTwoRooms) {
  // Two 10 × 10 m rooms in a fixed ship, 500 m³ in the first, joined at the floor by a 0.02 m² duct with
  // Σk = 4 (F = 0.5, taken as its Cd): 250 m³ cross while the head falls linearly from 5 m to 0, exactly the
  // formula's assumption, so T_f = 2·250/(0.02·0.5·√(2g·5)) = 5049 s. The run (dt = 0.1 s, first order)
  // reaches no flow within 0.2 % of it.
  const floodline::hull::Hull hull = floodline::testing::box_barge();
  const auto comps = fc::build_compartments(hull, {box_compartment("P", {40, 50}, {-5, 5}, {0, 10}),
                                                   box_compartment("S", {50, 60}, {-5, 5}, {0, 10})});
  fc::FloodingNetwork net;
  net.rooms = {0, 1};
  const double f = fr::cross_flooding_reduction_factor(4.0);
  fc::FloodOpening duct{"duct", 0, 1, 0.02, f, 0.0, 0.0, fc::FloodOpeningKind::cross_flooding};
  net.openings.push_back(duct);
  fc::FixedShipFloodingOptions o;
  o.sea_level_m = -1.0;  // the sea plays no part
  o.duration_s = 5200;
  o.dt_s = 0.1;
  o.record_every = 10;
  const fc::FloodingHistory h = fc::flood_fixed_ship(comps, net, o, {500.0, 0.0});
  ASSERT_TRUE(h.converged) << h.message;
  const double formula = fr::cross_flooding_time_s(250.0, 0.02, f, 5.0, 0.0);
  EXPECT_NEAR(formula, 5049.0, 1.0);
  double t_end = NAN;
  for (const auto& s : h.states)
    if (std::abs(s.flow_m3_per_s[0]) <= 1e-6) {
      t_end = s.time_s;
      break;
    }
  EXPECT_NEAR(t_end, formula, 2e-3 * formula);
}

TEST(IntermediateStages, LeastSIntermediateOverTheStagesNotTheFinal) {
  fc::ProgressiveFlooding run;
  run.status = fc::ProgressiveStatus::settled;
  run.stages = {stage(3, 0.10, 20), stage(8, 0.04, 6), stage(20, 0.0, 0)};  // the last is the final
  const auto a = fr::assess_intermediate_stages(run, ShipType::passenger);
  EXPECT_NEAR(a.s_intermediate, 0.909988, 1e-6);  // solas-b1.md §9: GZmax 0.04, range 6°, heel 8°
  EXPECT_EQ(a.governing_stage, 1);
  // A stage heeled beyond 15° gives 0 for a passenger ship; a cargo ship allows 30°.
  run.stages.insert(run.stages.begin(), stage(16, 0.10, 20));
  EXPECT_EQ(fr::assess_intermediate_stages(run, ShipType::passenger).s_intermediate, 0.0);
  EXPECT_NEAR(fr::assess_intermediate_stages(run, ShipType::cargo).s_intermediate, 0.909988, 1e-6);
  // No intermediate stage: 1.
  run.stages = {stage(5, 0.2, 30)};
  EXPECT_EQ(fr::assess_intermediate_stages(run, ShipType::passenger).s_intermediate, 1.0);
  // A run that capsizes gives 0.
  run.status = fc::ProgressiveStatus::capsizes;
  EXPECT_EQ(fr::assess_intermediate_stages(run, ShipType::passenger).s_intermediate, 0.0);
}

TEST(IntermediateStages, EqualisationBeyondTenMinutesGivesZero) {
  fc::ProgressiveFlooding run;
  run.status = fc::ProgressiveStatus::settled;
  run.has_cross_flooding = true;
  run.stages = {stage(3, 0.10, 20), stage(1, 0.2, 30)};
  run.equalisation_time_s = 590.0;
  EXPECT_EQ(fr::assess_intermediate_stages(run, ShipType::passenger).s_intermediate, 1.0);
  run.equalisation_time_s = 610.0;
  const auto a = fr::assess_intermediate_stages(run, ShipType::passenger);
  EXPECT_EQ(a.s_intermediate, 0.0);
  EXPECT_NE(a.reason.find("10 minutes"), std::string::npos) << a.reason;
  run.equalisation_time_s.reset();  // still flowing at the end of the run
  EXPECT_EQ(fr::assess_intermediate_stages(run, ShipType::passenger).s_intermediate, 0.0);
}

TEST(IntermediateStages, WingTankDamageWithADuctOnTheBoxBarge) {
  // Starboard wing tank breached, a duct to the port one, KG 8 m: the stage before cross-flooding (t = 0)
  // heels the barge 17.8°, the final stage is upright. For a passenger ship that first stage is beyond 15°:
  // s_intermediate = 0 and it governs; a cargo ship (30°) keeps 1, its GZ (0.48 m, 28°) above the caps. A
  // larger duct equalises sooner.
  const floodline::hull::Hull hull = floodline::testing::box_barge();
  const auto comps = fc::build_compartments(hull, {box_compartment("WS", {40, 60}, {6, 10}, {0, 10}),
                                                   box_compartment("WP", {40, 60}, {-10, -6}, {0, 10})});
  fc::LoadingCondition lc;
  lc.name = "LC";
  lc.items.push_back({"barge", 10250.0, {50.0, 0.0, 8.0}});
  auto run = [&](double area) {
    fc::FloodOpening duct{"duct", 0, 1, area, 0.8, 0.0, 0.0, fc::FloodOpeningKind::cross_flooding, 50.0};
    const fc::DamageCase d{"D", {0}};
    const auto net = fc::damage_network(comps, d, {duct});
    fc::ProgressiveFloodingOptions o;
    o.duration_s = 6000;
    o.dt_s = 1.0;
    return fc::flood_progressive({hull, comps, {}, {}}, lc, d, net, o);
  };
  const auto small = run(0.05), large = run(0.5);
  ASSERT_EQ(small.status, fc::ProgressiveStatus::settled) << small.message;
  ASSERT_EQ(large.status, fc::ProgressiveStatus::settled) << large.message;
  ASSERT_TRUE(small.equalisation_time_s && large.equalisation_time_s);
  EXPECT_LT(*large.equalisation_time_s, *small.equalisation_time_s);
  EXPECT_LE(*large.equalisation_time_s, fr::kMaxEqualisationTime_s);
  const fc::DamageResult& before = large.stages.front().result;
  EXPECT_EQ(large.stages.front().time_s, 0.0);
  EXPECT_GT(std::abs(before.equilibrium.attitude.heel_rad), 15 * kDeg);
  EXPECT_LT(std::abs(before.equilibrium.attitude.heel_rad), 30 * kDeg);
  EXPECT_NEAR(large.stages.back().result.equilibrium.attitude.heel_rad, 0.0, 1e-9);
  const auto passenger = fr::assess_intermediate_stages(large, ShipType::passenger);
  EXPECT_EQ(passenger.s_intermediate, 0.0);
  EXPECT_EQ(passenger.governing_stage, 0);
  const auto cargo = fr::assess_intermediate_stages(large, ShipType::cargo);
  EXPECT_EQ(cargo.s_intermediate, 1.0);
  EXPECT_GT(before.gz_max_m, 0.05);
}
