// The probabilistic index end to end on box ships small enough to check by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "floodline/base/error.hpp"
#include "floodline/regulations/probabilistic.hpp"
#include "index_figures.hpp"
#include "test_compartments.hpp"
#include "test_hulls.hpp"

namespace fc = floodline::compartments;
namespace fh = floodline::hull;
namespace fr = floodline::regulations;

using floodline::testing::box_compartment;

namespace {

// Box 100 × 20 × 10 m at T = 4 m, KG 5 m, four holds of one 25 m zone each.
struct FourZoneShip {
  fh::Hull hull{fh::make_box_mesh(100, 20, 10), {100, 20, 10, 50}};
  std::vector<fc::Compartment> comps;
  fc::LoadingCondition lc;
  fr::SubdivisionData data;
  explicit FourZoneShip(double mu) {
    std::vector<fc::CompartmentDefinition> defs;
    const char* names[4] = {"H1", "H2", "H3", "H4"};
    for (int k = 0; k < 4; ++k)
      defs.push_back(box_compartment(names[k], {25.0 * k, 25.0 * (k + 1)}, {-10, 10}, {0, 10}, mu));
    comps = fc::build_compartments(hull, defs);
    lc.name = "LC";
    lc.items.push_back({"ship", 100 * 20 * 4 * 1.025, {50, 0, 5}});
    data.ls_m = 100;
    data.breadth_m = 20;
    data.zones_x_m = {0, 25, 50, 75, 100};
  }
  fr::IndexResult index(const std::vector<fc::Opening>& openings = {}, int threads = 0) {
    fr::IndexOptions o;
    o.threads = threads;
    return fr::attained_subdivision_index({hull, comps, openings, {}}, {&lc, &lc, &lc}, data, o);
  }
};

// Case i of two indices: the same vertical levels, each with the same s_min, governing set and reason.
void expect_same_levels(const fr::CaseResult& a, const fr::CaseResult& b, std::size_t i) {
  ASSERT_EQ(a.levels.size(), b.levels.size()) << i;
  for (std::size_t m = 0; m < a.levels.size(); ++m) {
    EXPECT_EQ(a.levels[m].s_min, b.levels[m].s_min) << i;
    EXPECT_EQ(a.levels[m].governing, b.levels[m].governing) << i;
    EXPECT_EQ(a.levels[m].s_reason, b.levels[m].s_reason) << i;
  }
}

}  // namespace

TEST(Index, FourZoneBoxShipByHand) {
  // p (Reg. 7-1), Ls = 100 m ≤ 198 m: J_m = 10/33, J_k = 5/33, b11 = -65.34, b12 = 11, b21 = -7.26, b22
  // = 2.2. One 25 m zone, J = 0.25 > J_k, internal: p_2(0.25) = 0.1828403830; at a terminal ½(p_2 + J) =
  // 0.2164201915. Two zones, J = 0.5 > J_m: internal p_2(0.5) = J - E[y] = 0.5 - 20/297 = 0.4326599327;
  //   zones 1-2: ½(p_2(0.5) + 0.5) - 0.2164201915 - 0.1828403830 = 0.0670693918; zones 2-3: 0.4326599327 -
  //   2·0.1828403830 = 0.0669791667; zones 3-4 as 1-2.
  // Three zones: 1-3 and 2-4: 0.0001804503 each; all four zones: p = 0 (the case is dropped). Σ = 1.
  // s (Reg. 7-2), Δ = 8200 t (8000 m³), G at (50, 0, 5):
  //   3 zones flooded leave 25 × 20 × 10 = 5000 m³ < 8000 m³: the ship sinks, s = 0;
  //   zones 1-2 or 3-4 leave one half, which must carry G (at x = 50, its very end) on its vertical: only
  //   standing on end, i.e. it pitchpoles, s = 0;
  //   zones 2-3: level sinkage to 4·100/50 = 8 m, GM = 4 + 50·20³/(12·8000) - 5 = 3.17 m: s = 1;
  //   one zone: T' ≤ 5.3 m amidships (8.4° trim at the ends), GZmax > 1 m over 60°: s = 1.
  // A = A_s = A_p = A_l = 2·0.2164201915 + 2·0.1828403830 + 0.0669791667 = 0.8655003157.
  FourZoneShip ship(1.0);
  const fr::IndexResult r = ship.index();
  ASSERT_EQ(r.cases.size(), 9u);
  const double expected[9][4] = {{1, 1, 0.2164201915, 1}, {1, 2, 0.0670693918, 0}, {1, 3, 0.0001804503, 0},
                                 {2, 2, 0.1828403830, 1}, {2, 3, 0.0669791667, 1}, {2, 4, 0.0001804503, 0},
                                 {3, 3, 0.1828403830, 1}, {3, 4, 0.0670693918, 0}, {4, 4, 0.2164201915, 1}};
  for (std::size_t i = 0; i < 9; ++i) {
    const fr::GeneratedCase& g = r.cases[i];
    EXPECT_EQ(g.first_zone, expected[i][0]);
    EXPECT_EQ(g.last_zone, expected[i][1]);
    EXPECT_NEAR(g.p, expected[i][2], 1e-10);
    EXPECT_EQ(g.side, fr::DamageSide::both);
    EXPECT_EQ(g.barrier, 1);
    EXPECT_NEAR(g.r, 1.0, 1e-12);
    EXPECT_EQ(g.compartments.size(), static_cast<std::size_t>(g.last_zone - g.first_zone + 1));
  }
  for (const auto& c : r.results) {
    EXPECT_EQ(c.s, expected[c.case_index][3]) << "case " << c.case_index;
    const int n = r.cases[c.case_index].last_zone - r.cases[c.case_index].first_zone + 1;
    if (n == 3) {
      EXPECT_EQ(c.status, fc::DamageStatus::sinks);
    }
  }
  EXPECT_NEAR(r.attained_index, 0.8655003157, 1e-9);
  for (const auto& p : r.partial) EXPECT_NEAR(p.index, 0.8655003157, 1e-9);
  EXPECT_NEAR(r.required_index, 0.492063, 1e-6);
  EXPECT_TRUE(r.passes);
}

TEST(Index, CurvesStoppedAtTheTargetsGiveTheSameSAsCurvesInFull) {
  // A passenger ship (its curves stop only once s_mom is capped too, Reg. 7-2.4.1.2) whose heeling moment
  // puts the capping GZmax (0.04 + M/Δ) between the cases' GZmax, the same under SOLAS 2020 with its middle
  // holds ro-ro spaces (their sets' targets 0.20 m / 20°, MSC.421(98)), and a cargo ship (0.12 m / 16°):
  // stopped or in full, every case has the same s, level by level, and A the same bits; a stopped case's
  // GZmax and range are lower bounds of the full ones.
  enum class Kind { passenger, passenger_2020_roro, cargo };
  for (const Kind kind : {Kind::passenger, Kind::passenger_2020_roro, Kind::cargo}) {
    SCOPED_TRACE(static_cast<int>(kind));
    FourZoneShip ship(0.95);
    ship.data.type = kind == Kind::cargo ? fr::ShipType::cargo : fr::ShipType::passenger;
    ship.data.persons_n1 = 100;
    ship.data.persons_n2 = 100;
    if (kind == Kind::passenger_2020_roro) {
      ship.data.edition = fr::Edition::solas2020;
      ship.data.persons_on_board = 300;
      ship.comps[1].type = fc::SpaceType::ro_ro;
      ship.comps[2].type = fc::SpaceType::ro_ro;
    }
    auto run = [&](bool stop) {
      fr::IndexOptions o;
      o.stop_gz_curves_at_targets = stop;
      return fr::attained_subdivision_index({ship.hull, ship.comps, {}, {}}, {&ship.lc, &ship.lc, &ship.lc},
                                            ship.data, o);
    };
    std::vector<double> gz_max;
    for (const auto& c : run(false).results)
      if (c.status == fc::DamageStatus::survives) gz_max.push_back(c.gz_max_m);
    ASSERT_GE(gz_max.size(), 2u);
    std::sort(gz_max.begin(), gz_max.end());
    const double displacement_t = ship.lc.items[0].mass_t;
    if (kind == Kind::passenger)  // s_mom = 1 from the middle of the cases' GZmax on
      ship.data.survival_craft_moment_tm = (0.5 * (gz_max.front() + gz_max.back()) - 0.04) * displacement_t;
    // (The 2020 one has no heeling moment: its curves stop at the targets of their sets alone.)
    const fr::IndexResult stopped = run(true), full = run(false);
    EXPECT_EQ(stopped.attained_index, full.attained_index);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(stopped.partial[k].index, full.partial[k].index);
    ASSERT_EQ(stopped.results.size(), full.results.size());
    int stops = 0, s_mom_below_one = 0, roro_stops = 0;
    for (std::size_t i = 0; i < full.results.size(); ++i) {
      const fr::CaseResult &a = stopped.results[i], &b = full.results[i];
      EXPECT_EQ(a.s, b.s) << i;
      expect_same_levels(a, b, i);
      for (const fr::LevelResult& l : b.levels)
        s_mom_below_one += l.s_reason.find("s_mom") != std::string::npos ? 1 : 0;
      EXPECT_EQ(a.theta_e_deg, b.theta_e_deg) << i;
      EXPECT_FALSE(b.gz_stopped_at_targets) << i;
      if (a.gz_stopped_at_targets) {
        ++stops;
        EXPECT_LE(a.gz_max_m, b.gz_max_m) << i;
        EXPECT_LE(a.range_deg, b.range_deg) << i;
        const bool roro = std::any_of(a.final_set.begin(), a.final_set.end(), [&](std::size_t c) {
          return ship.comps[c].type == fc::SpaceType::ro_ro;
        });
        EXPECT_GE(a.range_deg, kind == Kind::passenger_2020_roro && roro ? 20.0 : 16.0) << i;
        roro_stops += roro ? 1 : 0;
      } else {
        EXPECT_EQ(a.gz_max_m, b.gz_max_m) << i;
        EXPECT_EQ(a.range_deg, b.range_deg) << i;
      }
    }
    EXPECT_GT(stops, 0);
    if (kind == Kind::passenger) {
      EXPECT_GT(s_mom_below_one, 0);  // the heeling moment decides some s
    }
    if (kind == Kind::passenger_2020_roro) {
      EXPECT_GT(roro_stops, 0);  // a ro-ro set's curve stopped at 20°, not 16°
    }
  }
}

TEST(Index, EveryCaseSurvivingGivesAOfOne) {
  FourZoneShip ship(0.0);  // nothing floods
  const fr::IndexResult r = ship.index();
  EXPECT_NEAR(r.attained_index, 1.0, 1e-12);
}

TEST(Index, NoCaseSurvivingGivesAOfZero) {
  // An unprotected opening below every final waterline: progressive flooding, s = 0 in every case
  // (SOLAS II-1/7-2.5.2.1).
  FourZoneShip ship(1.0);
  const fr::IndexResult r = ship.index({{"hole", {50, 0, 1}, fc::OpeningKind::unprotected, -1}});
  EXPECT_EQ(r.attained_index, 0.0);
  EXPECT_FALSE(r.passes);
  EXPECT_NE(r.reason.find("below R"), std::string::npos);
}

TEST(Index, BitIdenticalForOneAndTwoThreads) {
  FourZoneShip a(0.9), b(0.9);
  const fr::IndexResult r1 = a.index({}, 1), r2 = b.index({}, 2);
  EXPECT_EQ(r1.attained_index, r2.attained_index);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r1.partial[k].index, r2.partial[k].index);
  ASSERT_EQ(r1.results.size(), r2.results.size());
  for (std::size_t i = 0; i < r1.results.size(); ++i) EXPECT_EQ(r1.results[i].s, r2.results[i].s);
}

TEST(Index, WingTankCasesSplitPByBarrier) {
  // A port wing tank in zone 2 (b = 4 m): not symmetric, so both sides; per group the barriers' p add to p.
  fh::Hull hull(fh::make_box_mesh(100, 20, 10), {100, 20, 10, 50});
  const auto comps = fc::build_compartments(hull, {box_compartment("WING", {25, 50}, {6, 10}, {0, 10}, 0.95),
                                                   box_compartment("H2", {25, 50}, {-10, 6}, {0, 10}, 0.95)});
  fr::SubdivisionData d;
  d.ls_m = 100;
  d.breadth_m = 20;
  d.zones_x_m = {0, 25, 50, 75, 100};
  std::vector<fc::Placement> pl;
  for (const auto& c : comps) pl.push_back(fc::place(c, hull, d.zones_x_m, 4.0));
  ASSERT_FALSE(fr::arrangement_is_symmetric(comps, 20));
  const auto cases = fr::generate_cases(comps, pl, d, false);
  const auto coeff = fr::density_coefficients(100);
  double port_zone2 = 0, stbd_zone2 = 0;
  for (const auto& g : cases)
    if (g.first_zone == 2 && g.last_zone == 2) {
      (g.side == fr::DamageSide::port ? port_zone2 : stbd_zone2) += g.p;
      if (g.side == fr::DamageSide::port && g.barrier == 1) {
        EXPECT_NEAR(g.b_m, 4.0, 1e-9);
        ASSERT_EQ(g.compartments.size(), 1u);  // the wing tank alone
        EXPECT_EQ(comps[g.compartments[0]].name, "WING");
      }
    }
  EXPECT_NEAR(port_zone2, fr::p_zones(d.zones_x_m, 2, 1, coeff), 1e-12);
  EXPECT_NEAR(stbd_zone2, fr::p_zones(d.zones_x_m, 2, 1, coeff), 1e-12);
}

TEST(Index, BadSubdivisionDataIsAnInputError) {
  fr::SubdivisionData d;
  d.ls_m = 100;
  d.breadth_m = 20;
  d.zones_x_m = {0, 50, 40, 100};
  EXPECT_THROW(d.validate(), floodline::InputError);
  d.zones_x_m = {0, 50, 100};
  d.ls_m = 0;
  EXPECT_THROW(d.validate(), floodline::InputError);
  d.ls_m = 100;
  d.type = fr::ShipType::passenger;
  EXPECT_THROW(d.validate(), floodline::InputError);  // no persons on board
  d.persons_n1 = 100;
  d.persons_n2 = 10;
  EXPECT_NO_THROW(d.validate());
  d.edition = fr::Edition::solas2020;
  EXPECT_THROW(d.validate(), floodline::InputError);
}

TEST(Index, CompartmentOutsideTheZonesIsAnInputError) {
  FourZoneShip ship(1.0);
  ship.data.zones_x_m = {0, 25, 50, 75};
  ship.data.ls_m = 75;
  EXPECT_THROW(ship.index(), floodline::InputError);
}

TEST(Index, WeathertightOpeningUnderTheFinalWaterlineGivesSZero) {
  // SOLAS II-1/7-2.5.2.1 counts openings closed only weathertight too; a watertight one never counts.
  FourZoneShip a(1.0), b(1.0);
  const fr::IndexResult weathertight = a.index({{"hatch", {50, 0, 1}, fc::OpeningKind::weathertight, -1}});
  const fr::IndexResult watertight = b.index({{"manhole", {50, 0, 1}, fc::OpeningKind::watertight, -1}});
  EXPECT_EQ(weathertight.attained_index, 0.0);
  EXPECT_NEAR(watertight.attained_index, 0.8655003157, 1e-9);
}

TEST(Index, ImmersionLimitUnderTheFinalWaterlineGivesSZero) {
  // SOLAS II-1/7-2.5.2.2 and 7-2.5.3: a point that must stay dry. Every hold flooded sinks the box amidships
  // from 4 m to 5.3 m or more, so a point at 4.5 m there is under every final waterline and A is 0; one at
  // 9.9 m is under none and A is that of no limits, bit for bit.
  FourZoneShip plain(1.0);
  const fr::IndexResult none = plain.index();
  ASSERT_NEAR(none.attained_index, 0.8655003157, 1e-9);
  auto with_limit = [](double z_m, fr::ImmersionStages stages) {
    FourZoneShip b(1.0);
    b.data.immersion_limits = {{"route", {{50, 0, z_m}}, stages}};
    return b.index();
  };
  const fr::IndexResult low = with_limit(4.5, fr::ImmersionStages::final_stage);
  EXPECT_EQ(low.attained_index, 0.0);
  int by_limit = 0;  // the cases that float get s = 0 from the limit; the others capsize or sink
  for (std::size_t i = 0; i < low.results.size(); ++i) {
    const std::string& why = low.results[i].levels.front().s_reason;
    const std::string& was = none.results[i].levels.front().s_reason;
    if (none.results[i].s > 0.0) {
      EXPECT_EQ(why, "immersion limit route under the final waterline (7-2.5.2.2)") << i;
      ++by_limit;
    } else {
      EXPECT_EQ(why, was) << i;
    }
  }
  EXPECT_GT(by_limit, 0);
  EXPECT_EQ(low.warnings, none.warnings);  // above the intact waterline: no warning
  const fr::IndexResult every = with_limit(4.5, fr::ImmersionStages::every_stage);
  EXPECT_EQ(every.attained_index, 0.0);
  for (std::size_t i = 0; i < every.results.size(); ++i) {
    if (none.results[i].s > 0.0) {
      EXPECT_EQ(every.results[i].levels.front().s_reason,
                "immersion limit route under the final waterline (7-2.5.3)");
    }
  }
  const fr::IndexResult high = with_limit(9.9, fr::ImmersionStages::every_stage);
  EXPECT_EQ(high.attained_index, none.attained_index);
  // Under the intact waterline (4 m): every case s = 0, and a warning that says so for each condition.
  const fr::IndexResult wet = with_limit(3.0, fr::ImmersionStages::final_stage);
  EXPECT_EQ(wet.attained_index, 0.0);
  EXPECT_EQ(std::count_if(wet.warnings.begin(), wet.warnings.end(),
                          [](const std::string& w) {
                            return w.find("'route' is under the intact waterline") != std::string::npos;
                          }),
            3);
}

TEST(Index, EachCaseCarriesItsGoverningSetsDeckFreeboard) {
  // The box at T = 4 m with an end hold flooded trims until its deck there is under water, and still has
  // the GZ for s > 0: SOLAS bounds s there by openings and immersion limits only. Each case carries the deck
  // edge's freeboard at the final equilibrium of the set that governs it, the one flooding that set alone
  // gives (`damage`).
  FourZoneShip b(1.0);
  const fr::IndexResult r = b.index();
  int floating = 0, under = 0;
  for (const fr::CaseResult& c : r.results) {
    if (!fc::has_gz_figures(c.status)) continue;
    ++floating;
    ASSERT_TRUE(c.deck_freeboard_m);
    const fc::DamageResult d =
        fc::flood({b.hull, b.comps, {}, {}}, b.lc, {"D", c.levels.front().governing}, fc::FloodingOptions{});
    ASSERT_TRUE(d.deck_edge.least_m);
    EXPECT_NEAR(*c.deck_freeboard_m, *d.deck_edge.least_m, 1e-9);
    if (c.s > 0.0 && *c.deck_freeboard_m < 0.0) ++under;
  }
  EXPECT_GT(floating, 0);
  EXPECT_GT(under, 0);
}

TEST(Index, ImmersionLimitsAreInTheCacheKey) {
  // A design study's cache must not hand a variant with an immersion limit the s of one without.
  FourZoneShip b(1.0);
  fr::FloodingCache cache;
  fr::IndexOptions o;
  o.cache = &cache;
  const fr::IndexResult none =
      fr::attained_subdivision_index({b.hull, b.comps, {}, {}}, {&b.lc, &b.lc, &b.lc}, b.data, o);
  const std::size_t hits = cache.hits();
  b.data.immersion_limits = {{"route", {{50, 0, 4.5}}, fr::ImmersionStages::final_stage}};
  const fr::IndexResult with =
      fr::attained_subdivision_index({b.hull, b.comps, {}, {}}, {&b.lc, &b.lc, &b.lc}, b.data, o);
  EXPECT_GT(none.attained_index, 0.8);
  EXPECT_EQ(with.attained_index, 0.0);
  EXPECT_EQ(cache.hits(), hits);  // nothing reused
}

namespace {

// Box 100 × 20 × 10 m at T 4 m, KG 5 m, four 25 m zones: holds in zones 1, 3 and 4, and in zone 2 a hold
// between two wing tanks (|y| 6–10 m) that mirror each other. Flooding the port wing heels it about 4° to
// port: the water stands near 5 m at the port deck edge amidships of zone 2 and near 3.5 m at starboard's.
struct WingedShip {
  fh::Hull hull{fh::make_box_mesh(100, 20, 10), {100, 20, 10, 50}};
  std::vector<fc::Compartment> comps;
  fc::LoadingCondition lc;
  fr::SubdivisionData data;
  WingedShip() {
    comps = fc::build_compartments(hull, {box_compartment("H1", {0, 25}, {-10, 10}, {0, 10}, 1.0),
                                          box_compartment("WP2", {25, 50}, {6, 10}, {0, 10}, 1.0),
                                          box_compartment("H2", {25, 50}, {-6, 6}, {0, 10}, 1.0),
                                          box_compartment("WS2", {25, 50}, {-10, -6}, {0, 10}, 1.0),
                                          box_compartment("H3", {50, 75}, {-10, 10}, {0, 10}, 1.0),
                                          box_compartment("H4", {75, 100}, {-10, 10}, {0, 10}, 1.0)});
    lc.name = "LC";
    lc.items.push_back({"ship", 100 * 20 * 4 * 1.025, {50, 0, 5}});
    data.ls_m = 100;
    data.breadth_m = 20;
    data.zones_x_m = {0, 25, 50, 75, 100};
  }
  fr::IndexResult index(const std::vector<fc::Opening>& openings = {}) {
    return fr::attained_subdivision_index({hull, comps, openings, {}}, {&lc, &lc, &lc}, data, {});
  }
};

bool has_side(const fr::IndexResult& r, fr::DamageSide side) {
  return std::any_of(r.cases.begin(), r.cases.end(),
                     [&](const fr::GeneratedCase& g) { return g.side == side; });
}

bool warns(const fr::IndexResult& r, const std::string& text) {
  return std::any_of(r.warnings.begin(), r.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

}  // namespace

TEST(Index, AnImmersionLimitOnOneSideIsCountedOnThatSideOnly) {
  // Reg. 7.5: one side's cases stand for both only where nothing tells the sides apart. A limit at the port
  // deck edge of zone 2 (4.5 m) goes under when the port wing floods, not when the starboard one does; with
  // one side standing for both, the index saw only one of the two.
  WingedShip plain;
  const fr::IndexResult none = plain.index();
  ASSERT_TRUE(has_side(none, fr::DamageSide::both));
  ASSERT_FALSE(has_side(none, fr::DamageSide::port));
  const Eigen::Vector3d port_edge(37.5, 10.0, 4.5), starboard_edge(37.5, -10.0, 4.5);
  WingedShip pair;
  pair.data.immersion_limits = {{"route", {port_edge, starboard_edge}, fr::ImmersionStages::final_stage}};
  const fr::IndexResult both_sides = pair.index();
  EXPECT_FALSE(has_side(both_sides, fr::DamageSide::port));  // a mirrored pair keeps the symmetry
  WingedShip one;
  one.data.immersion_limits = {{"route", {port_edge}, fr::ImmersionStages::final_stage}};
  const fr::IndexResult port_only = one.index();
  EXPECT_TRUE(
      warns(port_only, "immersion limit route has a point with no mirror image about the centreline"));
  // The wing tank of zone 2 alone, at ds, on each side.
  auto wing = [](const fr::IndexResult& r, fr::DamageSide side) -> const fr::CaseResult& {
    for (const auto& c : r.results) {
      const fr::GeneratedCase& g = r.cases[c.case_index];
      if (c.draught == fc::Draught::ds && g.first_zone == 2 && g.last_zone == 2 && g.barrier == 1 &&
          g.side == side)
        return c;
    }
    throw std::runtime_error("no such case");
  };
  const fr::CaseResult& alone = wing(none, fr::DamageSide::both);
  ASSERT_GT(alone.s, 0.5);
  const fr::CaseResult& port = wing(port_only, fr::DamageSide::port);
  EXPECT_EQ(port.s, 0.0);
  EXPECT_EQ(port.levels.front().s_reason, "immersion limit route under the final waterline (7-2.5.2.2)");
  const fr::CaseResult& starboard = wing(port_only, fr::DamageSide::starboard);
  EXPECT_NEAR(starboard.s, alone.s, 1e-12);
  EXPECT_EQ(starboard.levels.front().s_reason, alone.levels.front().s_reason);
  // So A lies strictly between the ship without the limit and the ship with it on both sides.
  EXPECT_GT(none.attained_index - port_only.attained_index, 1e-3);
  EXPECT_GT(port_only.attained_index - both_sides.attained_index, 1e-3);
}

TEST(Index, AnOpeningOrALoadingOnOneSideMakesBothSidesComputed) {
  WingedShip plain;
  // A vent high on the port side only: both sides are computed.
  const fr::IndexResult vent = plain.index({{"vent", {60, 9, 9.9}, fc::OpeningKind::unprotected, -1}});
  EXPECT_TRUE(has_side(vent, fr::DamageSide::port));
  EXPECT_TRUE(has_side(vent, fr::DamageSide::starboard));
  EXPECT_TRUE(warns(vent, "opening vent has no mirror image"));
  // Its mirror image restores the symmetry.
  const fr::IndexResult vents = plain.index({{"vent P", {60, 9, 9.9}, fc::OpeningKind::unprotected, -1},
                                             {"vent S", {60, -9, 9.9}, fc::OpeningKind::unprotected, -1}});
  EXPECT_FALSE(has_side(vents, fr::DamageSide::port));
  EXPECT_TRUE(vents.warnings.empty());
  // The ship's masses 0.1 m off the centreline: both sides.
  WingedShip listing;
  listing.lc.items.front().centre_m.y() = 0.1;
  const fr::IndexResult off = listing.index();
  EXPECT_TRUE(has_side(off, fr::DamageSide::port));
  EXPECT_TRUE(warns(off, "load case LC has its masses off the centreline (TCG 0.1 m"));
  // A wing filled on one side only: both sides.
  WingedShip tank;
  tank.lc.tanks.push_back({1, 100.0, 1.0});
  tank.lc.items.front().mass_t -= 100.0;
  EXPECT_TRUE(warns(tank.index(), "load case LC fills WP2 but not its mirror image WS2 alike"));
}

TEST(Index, BadImmersionLimitIsAnInputError) {
  FourZoneShip b(1.0);
  b.data.immersion_limits = {{"route", {}, fr::ImmersionStages::final_stage}};
  EXPECT_THROW(b.index(), floodline::InputError);
  b.data.immersion_limits = {{"route", {{50, 0, 9}}, fr::ImmersionStages::final_stage},
                             {"route", {{60, 0, 9}}, fr::ImmersionStages::final_stage}};
  EXPECT_THROW(b.index(), floodline::InputError);
  b.data.immersion_limits = {{"route", {{50, 0, std::nan("")}}, fr::ImmersionStages::final_stage}};
  EXPECT_THROW(b.index(), floodline::InputError);
}

namespace {

// Box 100 × 20 × 10 m at T 5 m, KG 6 m, wing tanks WS/WP (x 40–60, |y| 6–10) joined by a duct.
struct CrossFloodedBarge {
  fh::Hull hull{fh::make_box_mesh(100, 20, 10), {100, 20, 10, 50}};
  std::vector<fc::Compartment> comps;
  fc::LoadingCondition lc;
  fr::SubdivisionData data;
  explicit CrossFloodedBarge(double duct_area_m2) {
    comps = fc::build_compartments(hull, {box_compartment("WS", {40, 60}, {6, 10}, {0, 10}, 1.0),
                                          box_compartment("WP", {40, 60}, {-10, -6}, {0, 10}, 1.0)});
    lc.name = "LC";
    lc.items.push_back({"barge", 10250.0, {50.0, 0.0, 6.0}});
    data.ls_m = 100;
    data.breadth_m = 20;
    data.zones_x_m = {0, 20, 40, 60, 80, 100};
    fc::FloodOpening duct{"duct", 0, 1, duct_area_m2, 0.8, 0.0, 0.0, fc::FloodOpeningKind::cross_flooding,
                          50.0};
    data.flood_openings = {duct};
  }
  // The ds result of the case whose first level floods one wing tank alone (the arrangement is symmetric:
  // one side stands for both).
  fr::CaseResult wing_case(fr::Edition edition) {
    data.edition = edition;
    const fr::IndexResult r =
        fr::attained_subdivision_index({hull, comps, {}, {}}, {&lc, &lc, &lc}, data, {});
    for (const auto& c : r.results)
      if (c.draught == fc::Draught::ds && c.levels.front().governing.size() == 1) return c;
    ADD_FAILURE() << "no case floods one wing tank alone";
    return {};
  }
};

}  // namespace

TEST(Index, CrossFloodingWithinTenMinutesJoinsTheFinalStage) {
  // A 0.3 m² duct equalises in about 6 minutes: the final stage is both tanks (upright); a cargo ship under
  // SOLAS 2020 with a cross-flooding device also has s_intermediate, here 1 (heel 6.9° < 30°, GZ ample).
  CrossFloodedBarge b(0.3);
  const fr::CaseResult c = b.wing_case(fr::Edition::solas2020);
  ASSERT_TRUE(c.equalisation_time_s.has_value());
  EXPECT_LT(*c.equalisation_time_s, 600.0);
  EXPECT_EQ(c.final_set, (std::vector<std::size_t>{0, 1}));
  EXPECT_NEAR(c.theta_e_deg, 0.0, 1e-6);
  EXPECT_EQ(c.s_intermediate, 1.0);
  EXPECT_EQ(c.s, 1.0);
}

TEST(Index, CrossFloodingBeyondTenMinutesGivesSZeroUnder2020) {
  // A 0.01 m² duct takes hours: SOLAS 2020 (cargo with a cross-flooding device) gives s_intermediate = 0,
  // so s = 0 (Reg. 7-2.2); SOLAS 2009 does not apply s_intermediate to cargo ships, and the run not having
  // settled, the final stage is the breached tank alone.
  CrossFloodedBarge b(0.01);
  const fr::CaseResult c2020 = b.wing_case(fr::Edition::solas2020);
  EXPECT_EQ(c2020.s_intermediate, 0.0);
  EXPECT_EQ(c2020.s, 0.0);
  const fr::CaseResult c2009 = b.wing_case(fr::Edition::solas2009);
  EXPECT_EQ(c2009.s_intermediate, 1.0);
  EXPECT_EQ(c2009.final_set.size(), 1u);
  EXPECT_GT(c2009.theta_e_deg, 5.0);
  EXPECT_GT(c2009.s, 0.9);
}

TEST(Index, EveryStageImmersionLimitUnderAnIntermediateWaterlineGivesSZero) {
  // Reg. 7-2.5.3 counts every stage: the wing tank flooding alone before the duct equalises heels the barge
  // towards it, and a point on that side's deck edge goes under at that stage though the final, upright
  // waterline leaves it dry. A final-stage limit there (7-2.5.2.2) does not count.
  CrossFloodedBarge probe(0.3);
  const fr::CaseResult base = probe.wing_case(fr::Edition::solas2009);
  ASSERT_EQ(base.s, 1.0);
  // The stages as the index runs them: the one wing tank (the case's first set) flooded in time.
  const std::size_t breached = base.levels.front().governing.front();
  fc::ProgressiveFloodingOptions po;
  po.duration_s = fr::IndexOptions{}.flooding_time_s;
  po.dt_s = fr::IndexOptions{}.flooding_dt_s;
  const fc::DamageCase dc{"wing", {breached}};
  const fc::ProgressiveFlooding run =
      fc::flood_progressive({probe.hull, probe.comps, {}, {}}, probe.lc, dc,
                            fc::damage_network(probe.comps, dc, probe.data.flood_openings), po);
  ASSERT_GE(run.stages.size(), 2u);
  // The deck edge amidships on the breached side; its height over each stage's waterline.
  const Eigen::Vector3d edge(50.0, probe.comps[breached].bounds.y_m[0] > 0 ? 10.0 : -10.0, 0.0);
  auto depth_below = [&](const fh::Attitude& a) {  // how far under the plane the edge's foot is
    return a.offset_m - fh::attitude_normal(a.heel_rad, a.trim_angle_rad).dot(edge);
  };
  double highest = 0.0;  // the waterline's height at the edge, m (the normal is within 10° of vertical)
  for (std::size_t k = 0; k + 1 < run.stages.size(); ++k)
    highest = std::max(highest, depth_below(run.stages[k].result.equilibrium.attitude));
  const double final_height = depth_below(run.stages.back().result.equilibrium.attitude);
  ASSERT_GT(highest, final_height + 0.2);  // the intermediate waterline stands clearly higher there
  const Eigen::Vector3d point = edge + Eigen::Vector3d(0, 0, 0.5 * (highest + final_height));
  for (const auto stages : {fr::ImmersionStages::every_stage, fr::ImmersionStages::final_stage}) {
    CrossFloodedBarge b(0.3);
    b.data.immersion_limits = {{"escape hatch", {point}, stages}};
    const fr::CaseResult c = b.wing_case(fr::Edition::solas2009);
    if (stages == fr::ImmersionStages::every_stage) {
      EXPECT_EQ(c.s, 0.0);
      EXPECT_NE(c.levels.front().s_reason.find("immersion limit escape hatch under the waterline of stage '"),
                std::string::npos)
          << c.levels.front().s_reason;
      EXPECT_NE(c.levels.front().s_reason.find("(7-2.5.3)"), std::string::npos);
    } else {
      EXPECT_EQ(c.s, 1.0) << c.levels.front().s_reason;
    }
  }
}

namespace {

// Box 100 × 20 × 10 m at T 4 m, four 25 m zones; in zones 2 and 3 a starboard hold (H2, H3) beside a port
// wing tank half full of fuel (WING2, WING3), and an air pipe of WING2 opening on the starboard deck at z 7
// m.
struct TankedShip {
  fh::Hull hull{fh::make_box_mesh(100, 20, 10), {100, 20, 10, 50}};
  std::vector<fc::Compartment> comps;
  std::vector<fc::Opening> openings;
  fc::LoadingCondition lc;
  fr::SubdivisionData data;
  TankedShip() {
    std::vector<fc::CompartmentDefinition> defs = {
        box_compartment("H1", {0, 25}, {-10, 10}, {0, 10}, 0.9),
        box_compartment("H2", {25, 50}, {-10, 6}, {0, 10}, 0.9),
        box_compartment("WING2", {25, 50}, {6, 10}, {0, 10}, 0.95),
        box_compartment("H3", {50, 75}, {-10, 6}, {0, 10}, 0.9),
        box_compartment("WING3", {50, 75}, {6, 10}, {0, 10}, 0.95)};
    defs[2].type = defs[4].type = fc::SpaceType::liquid;
    comps = fc::build_compartments(hull, defs);
    lc.name = "LC";
    const double fuel_t = 2 * 500.0 * 0.9;
    lc.tanks.push_back({2, 500.0, 0.9});
    lc.tanks.push_back({4, 500.0, 0.9});
    lc.items.push_back({"ship", 8200.0 - fuel_t, {50, -8.0 * fuel_t / (8200.0 - fuel_t), 5}});
    openings.push_back({"WING2 air pipe", {37.5, -9.5, 7.0}, fc::OpeningKind::unprotected, 2});
    data.ls_m = 100;
    data.breadth_m = 20;
    data.zones_x_m = {0, 25, 50, 75, 100};
  }
  fr::IndexResult index(bool share, bool screen = true) {
    fr::IndexOptions o;
    o.screen_gz_points = screen;
    o.threads = 2;
    o.share_calculations = share;
    return fr::attained_subdivision_index({hull, comps, openings, {}}, {&lc, &lc, &lc}, data, o);
  }
};

}  // namespace

TEST(Index, SharedFloodsAreTheOnesEachCalculationComputes) {
  // With the tanks kept (Reg. 7-3.1), {WING2} and {WING2, WING3} float as the intact ship does, and share a
  // flood. {H2, WING2} floats as {H2} does, but the air pipe into WING2 ends {H2}'s range and not
  // {H2, WING2}'s (an opening into a breached room does not count): a flood shared across that difference
  // would give one of them the other's s.
  TankedShip a, b;
  const fr::IndexResult shared = a.index(true), alone = b.index(false);
  EXPECT_GT(shared.floods_shared, 0);
  EXPECT_EQ(alone.floods_shared, 0);
  EXPECT_EQ(shared.evaluations, alone.evaluations);
  EXPECT_EQ(shared.attained_index, alone.attained_index);
  ASSERT_EQ(shared.results.size(), alone.results.size());
  bool cut_by_the_pipe = false;
  for (std::size_t i = 0; i < shared.results.size(); ++i) {
    const fr::CaseResult &x = shared.results[i], &y = alone.results[i];
    EXPECT_EQ(x.s, y.s) << i;
    EXPECT_EQ(x.status, y.status) << i;
    EXPECT_EQ(x.theta_e_deg, y.theta_e_deg) << i;
    EXPECT_EQ(x.gz_max_m, y.gz_max_m) << i;
    EXPECT_EQ(x.range_deg, y.range_deg) << i;
    EXPECT_EQ(x.final_set, y.final_set) << i;
    expect_same_levels(x, y, i);
    cut_by_the_pipe |= x.range_deg > 0.0 && x.range_deg < 16.0 - 1e-9;
  }
  EXPECT_TRUE(cut_by_the_pipe) << "the air pipe should end some range: the test needs it to mean anything";
}

TEST(Index, ScreenedCurvesGiveTheFiguresOfConvergedOnes) {
  // The index screens its GZ points and converges only those whose value a figure takes (GZmax, the ends
  // of an interpolation) or whose sign the screening leaves open (FloodingOptions::screen_gz_points). The
  // figures must be those of curves converged everywhere: θe the same (the equilibrium is untouched), the
  // range capped or interpolated where the pipe immerses between converged points (10⁻⁶°), GZmax within
  // twice the solver's lever tolerance (two converged points at the same heel from different guesses).
  TankedShip a, b;
  const fr::IndexResult screened = a.index(true, true), converged = b.index(true, false);
  const double lever_tol = 2.0 * fh::EquilibriumOptions{}.lever_tolerance_m * a.hull.particulars().length_m;
  EXPECT_NEAR(screened.attained_index, converged.attained_index, 1e-12);
  const int short_ranges =
      floodline::testing::expect_same_figures(screened, converged, lever_tol, 1e-6, 1e-9);
  EXPECT_GT(short_ranges, 0) << "the air pipe should end some range: its crossing is interpolated";
}

TEST(Index, ScreenedCurveConvergesThePointsItsFiguresTake) {
  // {H2} flooded: the air pipe into the intact WING2 immerses along the curve and ends the range there, so
  // θv is interpolated between two points and GZmax may be the lever interpolated at θv. Those points and
  // the GZmax point must be converged ones; the rest of the curve screened.
  TankedShip ship;
  fc::FloodingOptions fo;
  fo.stop_range_deg = 16.0;
  fo.stop_gz_m = 0.12;
  fo.screen_gz_points = true;
  const fc::Arrangement arr{ship.hull, ship.comps, ship.openings, {}};
  const fc::DamageResult r = fc::flood(arr, ship.lc, {"H2", {1}}, fo);
  fo.screen_gz_points = false;
  const fc::DamageResult c = fc::flood(arr, ship.lc, {"H2", {1}}, fo);
  ASSERT_EQ(r.status, fc::DamageStatus::survives);
  ASSERT_TRUE(r.theta_v_by_opening);
  ASSERT_EQ(c.status, fc::DamageStatus::survives);
  int screened = 0;
  bool at_theta_v = false;
  for (std::size_t k = 0; k < r.gz.size(); ++k) {
    screened += r.gz[k].screened ? 1 : 0;
    const double heel = std::abs(r.gz[k].heel_rad);
    if (heel == std::abs(r.heel_at_gz_max_rad)) {
      EXPECT_FALSE(r.gz[k].screened) << k;  // the GZmax point
    }
    if (k > 0 && std::abs(r.gz[k - 1].heel_rad) < std::abs(r.theta_v_rad) &&
        heel >= std::abs(r.theta_v_rad)) {  // the two points θv is interpolated between
      EXPECT_FALSE(r.gz[k - 1].screened) << k;
      EXPECT_FALSE(r.gz[k].screened) << k;
      at_theta_v = true;
    }
  }
  EXPECT_TRUE(at_theta_v);
  EXPECT_GT(screened, 3);
  const double tol = fh::EquilibriumOptions{}.lever_tolerance_m * ship.hull.particulars().length_m;
  EXPECT_EQ(r.equilibrium.attitude.heel_rad, c.equilibrium.attitude.heel_rad);
  EXPECT_NEAR(r.gz_max_m, c.gz_max_m, 2 * tol);
  EXPECT_NEAR(r.theta_v_rad, c.theta_v_rad, 1e-9);
  EXPECT_EQ(r.theta_v_opening, c.theta_v_opening);
  EXPECT_EQ(r.gz.size(), c.gz.size());
}
