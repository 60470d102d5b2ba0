// Load cases given by targets (GM, aft draft) and the calibration API: parameters are recovered from
// targets computed with known values; a full sea-water tank breached below the waterline leaves the ship
// as it was; bad plans are InputErrors naming file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/engine/calibration.hpp"
#include "floodline/engine/ship.hpp"
#include "floodline/io/calibration_plan.hpp"
#include "floodline/io/ship_file.hpp"
#include "test_hulls.hpp"

namespace fe = floodline::engine;
namespace ft = floodline::testing;

namespace {

// A box barge 100 x 20 x 10 m with a port wing tank, a starboard double-bottom tank and a centre hold;
// two load cases given by displacement, aft draft and GM.
const char* kShip = R"(ship:
  name: calibration barge
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - {name: WP, type: liquid, permeability: 1.0, box: {x_m: [40, 60], y_m: [6, 10], z_m: [1, 10]}}
  - {name: DBS, type: liquid, permeability: 1.0, box: {x_m: [20, 40], y_m: [-10, 0], z_m: [0, 1]}}
  - {name: H, type: dry_cargo, box: {x_m: [40, 60], y_m: [-10, 6], z_m: [1, 10]}}
loadcases:
  - name: A
    displacement_t: 10250
    draft_aft_m: 5.4
    tcg_m: 0
    gm_m: 2.5
    tanks:
      - {name: WP, fill: 0.3}
      - {name: DBS, fill: 0.6}
  - name: B
    displacement_t: 12300
    lcg_m: 50
    tcg_m: 0
    gm_m: 2.0
    tanks:
      - {name: DBS, fill: 1.0}
damage_cases:
  - {name: DW, compartments: [WP]}
  - {name: DD, compartments: [DBS]}
)";

std::string write(const std::string& name, const std::string& text) {
  const auto path = ft::temp_dir("calibration") / name;
  std::ofstream(path) << text;
  return path.string();
}

fe::Ship barge() {
  return floodline::io::load_ship(write("barge.yaml", kShip));
}

}  // namespace

TEST(LoadCaseTargets, KgAndLcgAreSolvedForGmAndAftDraft) {
  const fe::Ship ship = barge();
  const auto a = fe::loading_summary(ship, ship.loadcase("A")).equilibrium;
  EXPECT_NEAR(a.gm_m, 2.5, 1e-9);
  EXPECT_NEAR(a.draft_aft_m, 5.4, 1e-9);
  EXPECT_NEAR(std::abs(a.attitude.heel_rad), 0.0, 1e-6);  // total TCG 0 with the liquids level
  const auto b = fe::loading_summary(ship, ship.loadcase("B")).equilibrium;
  EXPECT_NEAR(b.gm_m, 2.0, 1e-9);
  // Box barge, LCG at mid-length: even keel at T = Δ/(ρLB) = 12300/(1.025·2000) = 6 m (closed form).
  EXPECT_NEAR(b.draft_aft_m, 6.0, 1e-9);
  EXPECT_NEAR(b.draft_fwd_m, 6.0, 1e-9);
  // The resolved KG is what makes GM: KM of the box at T = 6 is T/2 + B²/(12T) = 3 + 400/72; no free surface
  // (the only tank is full).
  ASSERT_TRUE(ship.loadcase("B").totals.has_value());
  EXPECT_NEAR(ship.loadcase("B").totals->vcg_m, 3.0 + 400.0 / 72.0 - 2.0, 1e-9);
}

TEST(LoadCaseTargets, ResolvedAgainAfterAFillChanges) {
  fe::Ship ship = barge();
  const auto p = fe::tank_fill(ship, "A", "WP", 0.0, 1.0);
  EXPECT_NEAR(p.start, 0.3, 1e-12);
  const fe::Ship changed = fe::apply_parameters(ship, {p}, {0.8});
  const auto e = fe::loading_summary(changed, changed.loadcase("A")).equilibrium;
  EXPECT_NEAR(e.gm_m, 2.5, 1e-9);
  EXPECT_NEAR(e.draft_aft_m, 5.4, 1e-9);
  EXPECT_NEAR(e.displacement_t, 10250.0, 1e-6);
}

TEST(LoadCaseTargets, UnreachableTargetIsAnInputError) {
  std::string text = kShip;
  const std::string from = "draft_aft_m: 5.4";
  text.replace(text.find(from), from.size(), "draft_aft_m: 40");  // deeper than the barge
  try {
    floodline::io::load_ship(write("deep.yaml", text));
    FAIL() << "loaded";
  } catch (const floodline::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("deep.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("load case 'A'"), std::string::npos) << m;
  }
}

TEST(DamagedGm, FullSeaWaterTankBelowTheWaterlineChangesNothing) {
  // Load case B: DBS full of sea water (ρ = 1.025, permeability 1) and wholly below the waterline. Breached,
  // the sea replaces the ballast: the righting moment is the intact one. On the intact displacement and by
  // added weight the GM is the intact GM; on the damaged displacement it is larger by Δ/(Δ − m).
  const fe::Ship ship = barge();
  const auto& lc = ship.loadcase("B");
  const double gm = fe::loading_summary(ship, lc).equilibrium.gm_m;
  const auto r = fe::damage_stability(ship, lc, ship.damage_case("DD"));
  EXPECT_NEAR(r.gm_intact_displacement_m, gm, 1e-9);
  EXPECT_NEAR(r.gm_added_weight_m, gm, 1e-9);
  const double m = 1.025 * 20.0 * 10.0 * 1.0;  // the tank's ballast, t
  EXPECT_NEAR(r.equilibrium.gm_m, gm * 12300.0 / (12300.0 - m), 1e-8);
  EXPECT_NEAR(r.equilibrium.draft_aft_m, fe::loading_summary(ship, lc).equilibrium.draft_aft_m, 1e-9);
}

TEST(Calibration, RecoversTheFaceAndFillThatMadeTheTargets) {
  // Truth: the wing tank's inboard face at y = 7.2 m and the double bottom's fill in A at 0.45. Targets: the
  // GM after breaching either tank in either load case, made with the truth. Each parameter shows in its own
  // target (WP is empty in B, so DW in B sees only the face; DD in A sees only the fill).
  const fe::Ship base = barge();
  const std::vector<fe::CalibrationParameter> params = {
      fe::compartment_face(base, "WP", fe::BoxFace::y_min, 6.0, 8.5),
      fe::tank_fill(base, "A", "DBS", 0.0, 1.0)};
  const fe::Ship truth = fe::apply_parameters(base, params, {7.2, 0.45});
  std::vector<fe::CalibrationTarget> targets;
  for (const char* lc : {"A", "B"})
    for (const char* dc : {"DW", "DD"}) {
      fe::CalibrationTarget t = fe::damage_gm_target(lc, dc, 0.0, fe::DamagedGm::intact_displacement);
      t.value = t.compute(truth);
      targets.push_back(t);
    }
  fe::CalibrationOptions o;
  o.x_tolerance_abs = 1e-7;
  o.f_tolerance_abs = 1e-16;
  const fe::CalibrationResult r = fe::calibrate(base, params, targets, o);
  ASSERT_EQ(r.status, fe::CalibrationStatus::converged) << r.message;
  EXPECT_NEAR(r.values[0], 7.2, 1e-4);
  EXPECT_NEAR(r.values[1], 0.45, 1e-4);
  for (double res : r.residual) EXPECT_LT(std::abs(res), 1e-6);
  ASSERT_TRUE(r.ship.has_value());
  // The fitted ship keeps its load cases' targets.
  EXPECT_NEAR(fe::loading_summary(*r.ship, r.ship->loadcase("A")).equilibrium.gm_m, 2.5, 1e-9);
  // Deterministic: the same problem gives the same numbers.
  const fe::CalibrationResult again = fe::calibrate(base, params, targets, o);
  EXPECT_EQ(again.values, r.values);
  EXPECT_EQ(again.evaluations, r.evaluations);
}

TEST(Calibration, StartOutsideTheBoundsIsAnInputError) {
  const fe::Ship base = barge();
  auto p = fe::compartment_face(base, "WP", fe::BoxFace::y_min, 7.0, 8.0);  // face is at 6
  EXPECT_THROW(fe::calibrate(base, {p}, {fe::intact_gm_target("A", 2.5)}), floodline::InputError);
}

TEST(CalibrationPlan, ReadsGroupsAndRejectsUnknownNames) {
  const fe::Ship ship = barge();
  const std::string good = write("plan.yaml", R"(damaged_gm: added_weight
sweeps: 2
max_evaluations: 50
groups:
  - name: wing
    parameters:
      - {compartment: WP, face: y_min, bounds: [6, 8.5]}
      - {loadcase: A, tank: WP, bounds: [0, 1]}
    targets:
      - {loadcase: A, damage_case: DW, gm_m: 2.3}
      - {loadcase: A, gm_m: 2.5}
)");
  const fe::CalibrationPlan plan = floodline::io::read_calibration_plan(good, ship);
  EXPECT_EQ(plan.damaged_gm, fe::DamagedGm::added_weight);
  EXPECT_EQ(plan.sweeps, 2);
  ASSERT_EQ(plan.groups.size(), 1u);
  EXPECT_EQ(plan.groups[0].parameters.size(), 2u);
  EXPECT_EQ(plan.groups[0].targets[1].damage_case, "");
  const fe::PlanOutcome ev = fe::run_calibration_plan(ship, plan, true);
  ASSERT_EQ(ev.targets.size(), 2u);
  EXPECT_NEAR(ev.targets[1].computed, 2.5, 1e-9);

  const std::string bad = write("bad.yaml", R"(groups:
  - name: wing
    parameters:
      - {compartment: NOPE, face: y_min, bounds: [6, 8.5]}
    targets:
      - {loadcase: A, gm_m: 2.5}
)");
  try {
    floodline::io::read_calibration_plan(bad, ship);
    FAIL() << "read";
  } catch (const floodline::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:4"), std::string::npos) << m;
    EXPECT_NE(m.find("NOPE"), std::string::npos) << m;
  }
}
