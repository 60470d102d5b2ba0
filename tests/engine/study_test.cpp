// Design studies (#15): a moved plane gives exactly the index of a ship file written with the plane there;
// the flooding cache changes nothing; impossible geometry names the parameter and the value; sweeps are
// deterministic; a written variant reads back to the same index; the optimiser stays in bounds.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/engine/study.hpp"
#include "floodline/io/ship_file.hpp"
#include "floodline/io/study_file.hpp"
#include "index_figures.hpp"
#include "test_hulls.hpp"

namespace fe = floodline::engine;
namespace fr = floodline::regulations;
namespace ft = floodline::testing;

namespace {

// A box barge with a double bottom (tanks half full in DP), wing tanks in zones 2-3 and holds; four zones.
const char* kBarge = R"(ship:
  name: study barge
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - {name: DB1, type: liquid, box: {x_m: [0, 25], y_m: [-10, 10], z_m: [0, 1.2]}}
  - {name: H1, type: dry_cargo, box: {x_m: [0, 25], y_m: [-10, 10], z_m: [1.2, 10]}}
  - {name: DB2, type: liquid, box: {x_m: [25, 50], y_m: [-10, 10], z_m: [0, 1.2]}}
  - {name: WP2, type: liquid, box: {x_m: [25, 50], y_m: [7, 10], z_m: [1.2, 10]}}
  - {name: WS2, type: liquid, box: {x_m: [25, 50], y_m: [-10, -7], z_m: [1.2, 10]}}
  - {name: H2, type: dry_cargo, box: {x_m: [25, 50], y_m: [-7, 7], z_m: [1.2, 10]}}
  - {name: DB3, type: liquid, box: {x_m: [50, 75], y_m: [-10, 10], z_m: [0, 1.2]}}
  - {name: WP3, type: liquid, box: {x_m: [50, 75], y_m: [7, 10], z_m: [1.2, 10]}}
  - {name: WS3, type: liquid, box: {x_m: [50, 75], y_m: [-10, -7], z_m: [1.2, 10]}}
  - {name: H3, type: dry_cargo, box: {x_m: [50, 75], y_m: [-7, 7], z_m: [1.2, 10]}}
  - {name: H4, type: dry_cargo, box: {x_m: [75, 100], y_m: [-10, 10], z_m: [0, 10]}}
loadcases:
  - {name: DS, displacement_t: 12000, lcg_m: 50, tcg_m: 0, vcg_m: 5.0}
  - name: DP
    displacement_t: 10000
    lcg_m: 50
    tcg_m: 0
    vcg_m: 5.0
    tanks:
      - {name: DB2, fill: 0.5}
      - {name: DB3, volume_m3: 300}
  - {name: DL, displacement_t: 8500, lcg_m: 50, tcg_m: 0, vcg_m: 5.2}
subdivision:
  zones_x_m: [0, 25, 50, 75, 100]
  initial_conditions: {ds: DS, dp: DP, dl: DL}
)";

std::string write(const std::string& name, const std::string& text) {
  const auto path = ft::temp_dir("study") / name;
  std::ofstream(path) << text;
  return path.string();
}

fe::StudyParameter plane(const std::string& name, fe::PlaneKind kind, double at, double lo, double hi,
                         int first = 0, int last = 0) {
  fe::StudyParameter p;
  p.name = name;
  p.kind = kind;
  p.base_m = at;
  p.lower_m = lo;
  p.upper_m = hi;
  p.first_zone = first;
  p.last_zone = last;
  return p;
}

// Every number the index reports, bit for bit.
void expect_same_index(const fr::IndexResult& a, const fr::IndexResult& b) {
  ASSERT_EQ(a.status, b.status);
  EXPECT_EQ(a.attained_index, b.attained_index);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(a.partial[k].index, b.partial[k].index);
  ASSERT_EQ(a.results.size(), b.results.size());
  for (std::size_t i = 0; i < a.results.size(); ++i) {
    EXPECT_EQ(a.results[i].s, b.results[i].s) << i;
    EXPECT_EQ(a.results[i].contribution, b.results[i].contribution) << i;
    EXPECT_EQ(a.results[i].gz_max_m, b.results[i].gz_max_m) << i;
  }
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  std::size_t at = 0;
  while ((at = s.find(from, at)) != std::string::npos) {
    s.replace(at, from.size(), to);
    at += to.size();
  }
  return s;
}

fr::IndexResult index_of(const fe::Ship& s) {
  return fe::subdivision_index(s);
}

class StudyBarge : public ::testing::Test {
 protected:
  void SetUp() override { ship_.emplace(floodline::io::load_ship(write("barge.yaml", kBarge))); }
  std::optional<fe::Ship> ship_;  // Ship has no default (its hull is built from a mesh)
};

}  // namespace

// Done-when of #15, on the barge: each kind of plane moved by the study equals the file written by hand.
TEST_F(StudyBarge, TransverseBulkheadEqualsAHandWrittenFile) {
  const auto p = plane("bhd50", fe::PlaneKind::transverse_bulkhead, 50, 40, 60);
  const fe::Ship moved = fe::apply_study(*ship_, {p}, {54.0});
  std::string text = replace_all(kBarge, "x_m: [25, 50]", "x_m: [25, 54]");
  text = replace_all(text, "x_m: [50, 75]", "x_m: [54, 75]");
  text = replace_all(text, "zones_x_m: [0, 25, 50, 75, 100]", "zones_x_m: [0, 25, 54, 75, 100]");
  // The DB3 volume was 300 m³ of its old capacity: the study keeps the fraction, so the hand-written file
  // gives the volume the fraction makes (printed to 17 digits, it reads back to the same bits).
  const double fraction = 300.0 / ship_->compartments[6].volume_m3;
  std::ostringstream v;
  v.precision(17);
  v << fraction * moved.compartments[6].volume_m3;
  text = replace_all(text, "volume_m3: 300", "volume_m3: " + v.str());
  const fe::Ship hand = floodline::io::load_ship(write("barge_bhd54.yaml", text));
  expect_same_index(index_of(moved), index_of(hand));
  EXPECT_EQ(moved.subdivision->data.zones_x_m[2], 54.0);
  EXPECT_EQ(moved.compartments[6].region.x_m[0], 54.0);
}

// Done-when of #15 on the example cargo ship itself: a hull from offsets, the compartments carved from it by
// CGAL, slack double-bottom tanks given as fractions of capacity. Each plane of
// examples/cargo-ship/study.yaml moved by the study gives, bit for bit, the index of the ship file edited by
// hand with the plane there.
class StudyCargoShip : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ifstream in(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
    std::stringstream text;
    text << in.rdbuf();
    // The hand-written variants live in a temp folder: their offsets are the example's own file.
    text_ =
        replace_all(text.str(), "offsets: hull.csv", "offsets: " FLOODLINE_EXAMPLES "/cargo-ship/hull.csv");
    ship_.emplace(floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml"));
  }
  // The same index as the ship file `edited` (written by hand), for the study's variant `values`.
  void expect_hand_written(const std::vector<fe::StudyParameter>& ps, const std::vector<double>& values,
                           const std::string& name, const std::string& edited) {
    ASSERT_NE(edited, text_) << "the hand edit changed nothing";
    const fe::Ship moved = fe::apply_study(*ship_, ps, values);
    const fe::Ship hand = floodline::io::load_ship(write(name, edited));
    ASSERT_EQ(moved.compartments.size(), hand.compartments.size());
    for (std::size_t i = 0; i < hand.compartments.size(); ++i)
      EXPECT_EQ(moved.compartments[i].volume_m3, hand.compartments[i].volume_m3) << hand.compartments[i].name;
    expect_same_index(index_of(moved), index_of(hand));
  }
  std::string text_;
  std::optional<fe::Ship> ship_;
};

TEST_F(StudyCargoShip, TransverseBulkheadEqualsAHandWrittenFile) {
  // bhd48, the engine room's forward bulkhead and zone limit 4, at 50 m: ten compartments and the zones move.
  std::string t = replace_all(text_, "x_m: [36, 48]", "x_m: [36, 50]");
  t = replace_all(t, "x_m: [48, 60]", "x_m: [50, 60]");
  t = replace_all(t, "36, 48, 60, 72", "36, 50, 60, 72");
  expect_hand_written({plane("bhd48", fe::PlaneKind::transverse_bulkhead, 48, 44, 52)}, {50.0},
                      "cargo_bhd50.yaml", t);
}

TEST_F(StudyCargoShip, LongitudinalBulkheadEqualsAHandWrittenFile) {
  // The wing-tank bulkheads of zones 5-8 (x = 48-96 m) at |y| = 9.5 m: wing tanks wider, holds narrower, and
  // the wing tanks of zone 4 and 9 as they were.
  std::istringstream lines(text_);
  std::string t, line;
  while (std::getline(lines, line)) {
    for (const char* zone : {"x_m: [48, 60]", "x_m: [60, 72]", "x_m: [72, 84]", "x_m: [84, 96]"})
      if (line.find(zone) != std::string::npos) {
        line = replace_all(line, "y_m: [10, 14]", "y_m: [9.5, 14]");
        line = replace_all(line, "y_m: [-14, -10]", "y_m: [-14, -9.5]");
        line = replace_all(line, "y_m: [-10, 10]", "y_m: [-9.5, 9.5]");
      }
    t += line + "\n";
  }
  expect_hand_written({plane("wing", fe::PlaneKind::longitudinal_bulkhead, 10, 9, 11, 5, 8)}, {9.5},
                      "cargo_wing95.yaml", t);
}

TEST_F(StudyCargoShip, DeckEqualsAHandWrittenFile) {
  // The tank top at 1.7 m: every double-bottom tank deeper (their fills kept as fractions, as the file gives
  // them), every hold, wing tank and engine-room space above it shallower; AP and FP, which run from the keel
  // to the deck, as they were.
  const std::string t =
      replace_all(replace_all(text_, "z_m: [0, 1.5]", "z_m: [0, 1.7]"), "z_m: [1.5, 16]", "z_m: [1.7, 16]");
  expect_hand_written({plane("tanktop", fe::PlaneKind::deck, 1.5, 1.2, 1.8)}, {1.7}, "cargo_deck17.yaml", t);
}

TEST_F(StudyBarge, LongitudinalBulkheadMovesBothSidesInItsZones) {
  const auto p = plane("wing", fe::PlaneKind::longitudinal_bulkhead, 7, 5, 9, 2, 3);
  const fe::Ship moved = fe::apply_study(*ship_, {p}, {6.0});
  std::string text = replace_all(kBarge, "y_m: [7, 10]", "y_m: [6, 10]");
  text = replace_all(text, "y_m: [-10, -7]", "y_m: [-10, -6]");
  text = replace_all(text, "y_m: [-7, 7]", "y_m: [-6, 6]");
  const fe::Ship hand = floodline::io::load_ship(write("barge_wing6.yaml", text));
  expect_same_index(index_of(moved), index_of(hand));
  // Only zones 2-3 are the bulkhead's: a longitudinal bulkhead in zone 2 alone leaves zone 3 as it was.
  const fe::Ship only2 =
      fe::apply_study(*ship_, {plane("w2", fe::PlaneKind::longitudinal_bulkhead, 7, 5, 9, 2, 2)}, {6.0});
  EXPECT_EQ(only2.compartments[3].region.y_m[0], 6.0);
  EXPECT_EQ(only2.compartments[7].region.y_m[0], 7.0);
}

TEST_F(StudyBarge, DeckMovesEveryFaceOnIt) {
  const auto p = plane("tanktop", fe::PlaneKind::deck, 1.2, 0.8, 1.6);
  const fe::Ship moved = fe::apply_study(*ship_, {p}, {1.5});
  const std::string text =
      replace_all(replace_all(kBarge, "z_m: [0, 1.2]", "z_m: [0, 1.5]"), "z_m: [1.2, 10]", "z_m: [1.5, 10]");
  std::string fixed = text;
  // DB3's 300 m³ kept as a fraction of the deeper tank's capacity.
  std::ostringstream v;
  v.precision(17);
  v << 300.0 / ship_->compartments[6].volume_m3 * moved.compartments[6].volume_m3;
  fixed = replace_all(fixed, "volume_m3: 300", "volume_m3: " + v.str());
  const fe::Ship hand = floodline::io::load_ship(write("barge_deck15.yaml", fixed));
  expect_same_index(index_of(moved), index_of(hand));
  // keep: volume keeps the 300 m³ instead.
  const fe::Ship kept = fe::apply_study(*ship_, {p}, {1.5}, fe::KeepTanks::volume);
  EXPECT_EQ(kept.loadcases[1].condition.tanks[1].volume_m3, 300.0);
  EXPECT_NE(moved.loadcases[1].condition.tanks[1].volume_m3, 300.0);
  // DB2 given as a fill fraction stays half full of the new capacity.
  EXPECT_EQ(moved.loadcases[1].condition.tanks[0].volume_m3, 0.5 * moved.compartments[2].volume_m3);
}

TEST_F(StudyBarge, OnlyCompartmentsWithAMovedFaceAreCarvedAgain) {
  // Two parameters, the deck at its base value: the compartments on the tank top keep the base ship's
  // carving (carving them again would give the same mesh at the cost of a corefinement each), those on the
  // moved bulkhead are carved afresh. Each compartment's capacity is marked in the base ship (an eighth of a
  // cubic metre more than its geometry holds), so what was carved again shows.
  fe::Ship marked = *ship_;
  for (auto& c : marked.compartments) c.volume_m3 += 0.125;
  auto is_marked = [&](const fe::Ship& s, std::size_t i) {
    return s.compartments[i].volume_m3 == ship_->compartments[i].volume_m3 + 0.125;
  };
  const std::vector<fe::StudyParameter> ps = {plane("bhd50", fe::PlaneKind::transverse_bulkhead, 50, 40, 60),
                                              plane("tanktop", fe::PlaneKind::deck, 1.2, 0.8, 1.6)};
  const fe::Ship v = fe::apply_study(marked, ps, {54.0, 1.2});
  for (std::size_t i = 0; i < v.compartments.size(); ++i) {
    const auto& x = v.compartments[i].region.x_m;
    // On the moved bulkhead (zones 2 and 3: DB2, WP2, WS2, H2, DB3, WP3, WS3, H3): carved again; the others
    // (DB1, H1, H4) have a face on the tank top or none on either plane, and nothing of theirs moved.
    EXPECT_EQ(is_marked(v, i), !(x[0] == 54.0 || x[1] == 54.0)) << v.compartments[i].name;
  }
  // At the base values nothing is carved again.
  const fe::Ship same = fe::apply_study(marked, ps, {50.0, 1.2});
  for (std::size_t i = 0; i < same.compartments.size(); ++i)
    EXPECT_TRUE(is_marked(same, i)) << same.compartments[i].name;
  // Carving again gives the same geometry bit for bit (the carving is deterministic), so skipping it changes
  // no result: the variant equals one whose tank-top compartments were carved again (deck moved and back;
  // tank contents kept as volumes, so the round trip leaves them exactly as they were).
  const auto keep = fe::KeepTanks::volume;
  const fe::Ship back = fe::apply_study(fe::apply_study(*ship_, ps, {54.0, 1.5}, keep),
                                        {plane("tanktop", fe::PlaneKind::deck, 1.5, 0.8, 1.6)}, {1.2}, keep);
  const fe::Ship direct = fe::apply_study(*ship_, ps, {54.0, 1.2}, keep);
  for (std::size_t i = 0; i < direct.compartments.size(); ++i)
    EXPECT_EQ(direct.compartments[i].volume_m3, back.compartments[i].volume_m3)
        << direct.compartments[i].name;
  expect_same_index(index_of(direct), index_of(back));
}

TEST_F(StudyBarge, CacheGivesTheSameIndexAndReusesWhatDidNotChange) {
  const std::vector<fe::StudyParameter> ps = {plane("bhd75", fe::PlaneKind::transverse_bulkhead, 75, 65, 85)};
  fr::FloodingCache cache;
  fr::IndexOptions with;
  with.cache = &cache;
  const fe::Ship base = fe::apply_study(*ship_, ps, {75.0});
  const fr::IndexResult b1 = fe::subdivision_index(base, std::nullopt, with);
  EXPECT_EQ(b1.evaluations_reused, 0);
  for (double x : {70.0, 80.0, 75.0}) {
    const fe::Ship v = fe::apply_study(*ship_, ps, {x});
    const fr::IndexResult cached = fe::subdivision_index(v, std::nullopt, with);
    const fr::IndexResult full = fe::subdivision_index(v);
    expect_same_index(cached, full);
    EXPECT_GT(cached.evaluations_reused, 0) << x;  // the cases aft of zone 3 keep their rooms
    if (x == 75.0) {
      EXPECT_EQ(cached.evaluations_reused, cached.evaluations);  // the base again: all stored
    }
  }
  // Thread counts do not matter through the cache either.
  fr::IndexOptions one = with;
  one.threads = 1;
  expect_same_index(fe::subdivision_index(fe::apply_study(*ship_, ps, {82.0}), std::nullopt, one),
                    fe::subdivision_index(fe::apply_study(*ship_, ps, {82.0})));
}

// engine::CarvingCache: a compartment taken from it is the one carving gives, bit for bit; it is keyed by
// everything the carving reads (another hull with the same compartment names and boxes misses); its bound
// keeps nothing when reached and changes no result; and the thread count changes no carving.
TEST_F(StudyBarge, CarvingCacheGivesTheCompartmentsCarvingGives) {
  auto expect_same_ship = [](const fe::Ship& a, const fe::Ship& b) {
    ASSERT_EQ(a.compartments.size(), b.compartments.size());
    for (std::size_t i = 0; i < a.compartments.size(); ++i) {
      const auto &x = a.compartments[i], &y = b.compartments[i];
      EXPECT_EQ(x.volume_m3, y.volume_m3) << x.name;
      EXPECT_EQ(x.bounds.x_m, y.bounds.x_m) << x.name;
      EXPECT_EQ(x.bounds.z_m, y.bounds.z_m) << x.name;
      EXPECT_EQ(x.permeability.dp, y.permeability.dp) << x.name;
      EXPECT_TRUE(x.geometry.mesh().vertices == y.geometry.mesh().vertices) << x.name;
      EXPECT_TRUE(x.geometry.mesh().triangles == y.geometry.mesh().triangles) << x.name;
    }
    for (std::size_t l = 0; l < a.loadcases.size(); ++l)
      for (std::size_t t = 0; t < a.loadcases[l].condition.tanks.size(); ++t)
        EXPECT_EQ(a.loadcases[l].condition.tanks[t].volume_m3, b.loadcases[l].condition.tanks[t].volume_m3);
  };
  const std::vector<fe::StudyParameter> ps = {plane("bhd50", fe::PlaneKind::transverse_bulkhead, 50, 40, 60),
                                              plane("tanktop", fe::PlaneKind::deck, 1.2, 0.8, 1.6)};
  const auto fraction = fe::KeepTanks::fraction;
  fe::CarvingCache cache;
  const fe::Ship first = fe::apply_study(*ship_, ps, {54.0, 1.0}, fraction, &cache, 2);
  // Every compartment but H4 has a face on one of the planes: ten carved, none found.
  EXPECT_EQ(cache.misses(), 10u);
  EXPECT_EQ(cache.hits(), 0u);
  EXPECT_EQ(cache.size(), 10u);
  EXPECT_GT(cache.bytes(), 0u);
  expect_same_ship(first, fe::apply_study(*ship_, ps, {54.0, 1.0}));
  // The same point again: all ten from the cache, the same ship and index.
  const fe::Ship again = fe::apply_study(*ship_, ps, {54.0, 1.0}, fraction, &cache, 1);
  EXPECT_EQ(cache.hits(), 10u);
  EXPECT_EQ(cache.misses(), 10u);
  expect_same_ship(again, first);
  expect_same_index(index_of(again), index_of(first));
  // Another bulkhead position at the same tank top: DB1 and H1 lie on the tank top only, so they are found;
  // the eight on the bulkhead (DB2, DB3 and H2, H3 on both planes) are carved.
  const fe::Ship other = fe::apply_study(*ship_, ps, {46.0, 1.0}, fraction, &cache, 2);
  EXPECT_EQ(cache.hits(), 12u);
  EXPECT_EQ(cache.misses(), 18u);
  expect_same_ship(other, fe::apply_study(*ship_, ps, {46.0, 1.0}, fraction, nullptr, 1));
  // Another hull with the same names and boxes (the barge a metre deeper) does not take this one's carvings.
  const fe::Ship deeper = floodline::io::load_ship(
      write("barge_deeper.yaml", replace_all(kBarge, "depth_m: 10}", "depth_m: 11}")));
  const std::uint64_t hits = cache.hits();
  expect_same_ship(fe::apply_study(deeper, ps, {54.0, 1.0}, fraction, &cache, 2),
                   fe::apply_study(deeper, ps, {54.0, 1.0}));
  EXPECT_EQ(cache.hits(), hits);
  // A cache with no room keeps nothing and changes nothing.
  fe::CarvingCache none(0);
  expect_same_ship(fe::apply_study(*ship_, ps, {54.0, 1.0}, fraction, &none, 2), first);
  expect_same_ship(fe::apply_study(*ship_, ps, {54.0, 1.0}, fraction, &none, 2), first);
  EXPECT_EQ(none.size(), 0u);
  EXPECT_EQ(none.bytes(), 0u);
  EXPECT_EQ(none.hits(), 0u);
  EXPECT_EQ(none.misses(), 20u);
  // A sweep's points through evaluate_variant: the same as without the cache.
  fe::CarvingCache points;
  for (double x : {46.0, 54.0, 46.0}) {
    const fe::StudyPoint with = fe::evaluate_variant(*ship_, ps, {x, 1.0}, fraction, nullptr, {}, &points);
    const fe::StudyPoint without = fe::evaluate_variant(*ship_, ps, {x, 1.0}, fraction, nullptr, {});
    EXPECT_EQ(with.attained_index, without.attained_index) << x;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(with.partial[k], without.partial[k]) << x;
  }
  EXPECT_EQ(points.hits(), 12u);  // the third point all found, and the second's DB1 and H1
}

TEST_F(StudyBarge, ImpossibleGeometryNamesTheParameterAndValue) {
  auto message = [&](const fe::StudyParameter& p, double v) {
    try {
      fe::apply_study(*ship_, {p}, {v});
    } catch (const floodline::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // The double bottom vanishes.
  const std::string vanish = message(plane("tanktop", fe::PlaneKind::deck, 1.2, 0.0, 2.0), 0.0);
  EXPECT_NE(vanish.find("'tanktop' = 0 m"), std::string::npos) << vanish;
  EXPECT_NE(vanish.find("would vanish"), std::string::npos) << vanish;
  // A bulkhead moved past its neighbour (zone limits no longer increase).
  const std::string past = message(plane("bhd50", fe::PlaneKind::transverse_bulkhead, 50, 20, 80), 76.0);
  EXPECT_NE(past.find("'bhd50' = 76 m"), std::string::npos) << past;
  // A wing bulkhead moved out to the shell: the wing tank vanishes.
  const std::string out = message(plane("wing", fe::PlaneKind::longitudinal_bulkhead, 7, 5, 10, 2, 3), 10.0);
  EXPECT_NE(out.find("would vanish"), std::string::npos) << out;
  // Outside the range.
  EXPECT_NE(
      message(plane("bhd50", fe::PlaneKind::transverse_bulkhead, 50, 45, 55), 56.0).find("outside its range"),
      std::string::npos);
  // Nothing on the plane, and a terminal of Ls.
  EXPECT_THROW(fe::plane_members(*ship_, plane("none", fe::PlaneKind::transverse_bulkhead, 33, 30, 36)),
               floodline::InputError);
  EXPECT_THROW(fe::plane_members(*ship_, plane("ap", fe::PlaneKind::transverse_bulkhead, 0, 0, 5)),
               floodline::InputError);
  // An impossible point of a sweep is a point with a message, not an exception, in evaluate_variant.
  const fe::StudyPoint pt = fe::evaluate_variant(*ship_, {plane("tanktop", fe::PlaneKind::deck, 1.2, 0, 2)},
                                                 {0.0}, fe::KeepTanks::fraction, nullptr, {});
  EXPECT_FALSE(pt.valid);
  EXPECT_NE(pt.message.find("tanktop"), std::string::npos);
}

namespace {

// A closed prism as OFF, each quad wound outward: x from xs.front() to xs.back() with a ring of vertices at
// each x between (its long faces cut there into two quads each), y over ys, z over zs.
std::string prism_off(const std::vector<double>& xs, std::array<double, 2> ys, std::array<double, 2> zs) {
  std::vector<Eigen::Vector3d> v;
  for (double x : xs)
    for (double y : ys)
      for (double z : zs) v.push_back({x, y, z});
  auto id = [](std::size_t ix, int iy, int iz) { return static_cast<int>(ix * 4 + iy * 2 + iz); };
  std::vector<std::array<int, 4>> quads;
  const std::size_t n = xs.size();
  quads.push_back({id(0, 0, 0), id(0, 1, 0), id(0, 1, 1), id(0, 0, 1)});
  quads.push_back({id(n - 1, 0, 0), id(n - 1, 1, 0), id(n - 1, 1, 1), id(n - 1, 0, 1)});
  const std::array<std::pair<int, int>, 4> around = {{{0, 0}, {0, 1}, {1, 1}, {1, 0}}};  // (iy, iz)
  for (std::size_t ix = 0; ix + 1 < n; ++ix)
    for (std::size_t k = 0; k < 4; ++k) {  // the side from one corner of the section to the next
      const auto [y0, z0] = around[k];
      const auto [y1, z1] = around[(k + 1) % 4];
      quads.push_back({id(ix, y0, z0), id(ix, y1, z1), id(ix + 1, y1, z1), id(ix + 1, y0, z0)});
    }
  const Eigen::Vector3d centre(0.5 * (xs.front() + xs.back()), 0.5 * (ys[0] + ys[1]), 0.5 * (zs[0] + zs[1]));
  std::ostringstream o;
  o.precision(17);
  o << "OFF\n" << v.size() << " " << quads.size() << " 0\n";
  for (const auto& p : v) o << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (auto q : quads) {
    const Eigen::Vector3d nrm = (v[q[1]] - v[q[0]]).cross(v[q[2]] - v[q[0]]);
    const Eigen::Vector3d mid = 0.25 * (v[q[0]] + v[q[1]] + v[q[2]] + v[q[3]]);
    if (nrm.dot(mid - centre) < 0) std::swap(q[1], q[3]);
    o << "4 " << q[0] << " " << q[1] << " " << q[2] << " " << q[3] << "\n";
  }
  return o.str();
}

// The forward space M of the mesh barge below: x from x_aft past the bow to 101 m (the hull clips it),
// |y| ≤ 11, z −1…11, with a ring of vertices at x = 70.
std::string forward_space_off(double x_aft) {
  return prism_off({x_aft, 70.0, 101.0}, {-11.0, 11.0}, {-1.0, 11.0});
}

// A barge whose after hold A is a box and whose forward space M is its own mesh.
std::string mesh_barge(const std::string& mesh_entry) {
  return R"(ship: {name: mesh barge, type: cargo, subdivision_length_m: 100, breadth_m: 20}
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - {name: A, type: dry_cargo, box: {x_m: [0, 40], y_m: [-10, 10], z_m: [0, 10]}}
  - {name: M, type: dry_cargo, )" +
         mesh_entry + R"(}
loadcases:
  - {name: DS, displacement_t: 6000, lcg_m: 50, tcg_m: 0, vcg_m: 5.0}
  - {name: DP, displacement_t: 5500, lcg_m: 50, tcg_m: 0, vcg_m: 5.0}
  - {name: DL, displacement_t: 5000, lcg_m: 50, tcg_m: 0, vcg_m: 5.2}
subdivision:
  zones_x_m: [0, 40, 100]
  initial_conditions: {ds: DS, dp: DP, dl: DL}
)";
}

class StudyMeshCompartment : public ::testing::Test {
 protected:
  void SetUp() override {
    write("m.off", forward_space_off(40));
    ship_.emplace(floodline::io::load_ship(write("mesh_barge.yaml", mesh_barge("mesh: m.off"))));
  }
  std::optional<fe::Ship> ship_;
};

}  // namespace

// #15: "compartments on a moved plane follow it (box compartments by their faces, mesh compartments carved
// again)". The mesh's vertices on x = 40 move to 44; the index is the one of the ship file whose mesh was
// written with them there.
TEST_F(StudyMeshCompartment, TransverseBulkheadMovesItsVerticesAndEqualsAHandWrittenMesh) {
  const auto p = plane("bhd40", fe::PlaneKind::transverse_bulkhead, 40, 36, 50);
  const fe::PlaneMembers m = fe::plane_members(*ship_, p);
  ASSERT_EQ(m.mesh_vertices.size(), 1u);
  EXPECT_EQ(m.mesh_vertices[0].first, 1u);
  EXPECT_EQ(m.mesh_vertices[0].second.size(), 4u);  // the four corners of its aft end, not the ring at 70
  const fe::Ship moved = fe::apply_study(*ship_, {p}, {44.0});
  const auto& mesh = *moved.compartments[1].own_mesh;
  const auto& was = *ship_->compartments[1].own_mesh;
  ASSERT_EQ(mesh.vertices.size(), was.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if (was.vertices[i].x() == 40.0) {
      EXPECT_EQ(mesh.vertices[i], Eigen::Vector3d(44.0, was.vertices[i].y(), was.vertices[i].z()));
    } else {
      EXPECT_EQ(mesh.vertices[i], was.vertices[i]);
    }
  EXPECT_EQ(moved.compartments[0].region.x_m[1], 44.0);
  EXPECT_EQ(moved.subdivision->data.zones_x_m[1], 44.0);
  EXPECT_NEAR(moved.compartments[1].volume_m3, 56.0 * 20.0 * 10.0, 1e-9 * 56.0 * 200.0);
  write("m44.off", forward_space_off(44));
  const fe::Ship hand = floodline::io::load_ship(
      write("mesh_barge44.yaml",
            replace_all(replace_all(mesh_barge("mesh: m44.off"), "x_m: [0, 40]", "x_m: [0, 44]"),
                        "[0, 40, 100]", "[0, 44, 100]")));
  const fr::IndexResult moved_index = index_of(moved);
  EXPECT_GT(moved_index.attained_index, 0.1);  // the rooms' floods survive: s and A say something
  expect_same_index(moved_index, index_of(hand));
  // At its base value the plane moves nothing: the base's own mesh and carving stand.
  EXPECT_EQ(fe::apply_study(*ship_, {p}, {40.0}).compartments[1].own_mesh, ship_->compartments[1].own_mesh);
}

TEST_F(StudyMeshCompartment, AMoveThatWouldFoldTheMeshNamesTheVertex) {
  const auto p = plane("bhd40", fe::PlaneKind::transverse_bulkhead, 40, 36, 80);
  try {
    fe::apply_study(*ship_, {p}, {72.0});  // past the ring of vertices at x = 70
    FAIL() << "no error";
  } catch (const floodline::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'bhd40' = 72 m"), std::string::npos) << msg;
    EXPECT_NE(msg.find("compartment 'M'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(70, "), std::string::npos) << msg;
    EXPECT_NE(msg.find("fold"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(fe::apply_study(*ship_, {p}, {69.0}));
  // A deck through the mesh's middle holds no face of it: nothing to move, an error naming the plane.
  EXPECT_THROW(fe::plane_members(*ship_, plane("deck5", fe::PlaneKind::deck, 5, 4, 6)),
               floodline::InputError);
}

TEST_F(StudyMeshCompartment, WrittenVariantWritesTheMovedMeshAndReadsBackToTheSameIndex) {
  const auto p = plane("bhd40", fe::PlaneKind::transverse_bulkhead, 40, 36, 50);
  const fe::Ship v = fe::apply_study(*ship_, {p}, {43.123456789012345});
  const auto dir = ft::temp_dir("study_write_mesh");
  const auto out = dir / "best.yaml";
  floodline::io::write_ship_variant(ship_->source_path, *ship_, v, out.string());
  EXPECT_TRUE(std::filesystem::exists(dir / "best.2.M.off"));
  const fe::Ship again = floodline::io::load_ship(out.string());
  EXPECT_TRUE(again.compartments[1].own_mesh->vertices == v.compartments[1].own_mesh->vertices);
  EXPECT_TRUE(again.compartments[1].geometry.mesh().vertices == v.compartments[1].geometry.mesh().vertices);
  expect_same_index(index_of(v), index_of(again));
}

// The other two kinds of plane on mesh compartments: a tank top on a mesh double bottom (its top face moves,
// its bottom, below the keel, does not) and wing bulkheads at |y| = 7 on mesh wing tanks, both sides. The
// moved ship equals the one whose meshes and boxes were written there by hand.
TEST(StudyMeshCompartments, DeckAndLongitudinalBulkheadEqualHandWrittenMeshes) {
  auto ship_text = [](double tanktop, double wing, const std::string& tag) {
    write("db" + tag + ".off", prism_off({-1.0, 40.0}, {-11.0, 11.0}, {-1.0, tanktop}));
    write("wp" + tag + ".off", prism_off({40.0, 101.0}, {wing, 11.0}, {-1.0, 11.0}));
    write("ws" + tag + ".off", prism_off({40.0, 101.0}, {-11.0, -wing}, {-1.0, 11.0}));
    std::ostringstream o;
    o.precision(17);
    o << "ship: {name: mesh barge, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
      << "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\ncompartments:\n"
      << "  - {name: DB, type: liquid, mesh: db" << tag << ".off}\n"
      << "  - {name: H, type: dry_cargo, box: {x_m: [0, 40], y_m: [-10, 10], z_m: [" << tanktop << ", 10]}}\n"
      << "  - {name: WP, type: liquid, mesh: wp" << tag << ".off}\n"
      << "  - {name: WS, type: liquid, mesh: ws" << tag << ".off}\n"
      << "  - {name: C, type: dry_cargo, box: {x_m: [40, 100], y_m: [" << -wing << ", " << wing
      << "], z_m: [0, 10]}}\n"
      << "loadcases:\n  - {name: DS, displacement_t: 12000, lcg_m: 50, tcg_m: 0, vcg_m: 5.0}\n"
      << "  - name: DP\n    displacement_t: 10000\n    lcg_m: 50\n    tcg_m: 0\n    vcg_m: 5.0\n"
      << "    tanks: [{name: DB, fill: 0.5}, {name: WP, fill: 0.3}, {name: WS, fill: 0.3}]\n"
      << "  - {name: DL, displacement_t: 8500, lcg_m: 50, tcg_m: 0, vcg_m: 5.2}\n"
      << "subdivision:\n  zones_x_m: [0, 40, 100]\n  initial_conditions: {ds: DS, dp: DP, dl: DL}\n";
    return write("mesh_tanks" + tag + ".yaml", o.str());
  };
  const fe::Ship base = floodline::io::load_ship(ship_text(1.2, 7.0, ""));
  const std::vector<fe::StudyParameter> ps = {
      plane("tanktop", fe::PlaneKind::deck, 1.2, 1.0, 2.0),
      plane("wing", fe::PlaneKind::longitudinal_bulkhead, 7, 6, 9, 2, 2)};
  const fe::PlaneMembers deck = fe::plane_members(base, ps[0]);
  ASSERT_EQ(deck.mesh_vertices.size(), 1u);  // DB's four top corners
  EXPECT_EQ(deck.mesh_vertices[0].second.size(), 4u);
  const fe::PlaneMembers wing = fe::plane_members(base, ps[1]);
  ASSERT_EQ(wing.mesh_vertices.size(), 2u);  // WP's four inboard corners at y = 7, WS's at y = -7
  const fe::Ship moved = fe::apply_study(base, ps, {1.5, 8.0});
  const fe::Ship hand = floodline::io::load_ship(ship_text(1.5, 8.0, "_hand"));
  for (std::size_t i = 0; i < moved.compartments.size(); ++i)
    EXPECT_EQ(moved.compartments[i].volume_m3, hand.compartments[i].volume_m3) << moved.compartments[i].name;
  const fr::IndexResult moved_index = index_of(moved);
  EXPECT_GT(moved_index.attained_index, 0.1);
  expect_same_index(moved_index, index_of(hand));
}

// A longitudinal bulkhead moves a mesh's face on the side where it has one: a centre space reaching y = 7.5
// to starboard but with its face at y = 7 to port only keeps its starboard side, whose vertices (|y| = 7.5,
// between 7 and 8) are not in the way of the port face's move.
TEST(StudyMeshCompartments, ALongitudinalBulkheadLooksOnlyAtTheSideOfItsFace) {
  write("centre.off", prism_off({40.0, 60.0}, {-7.5, 7.0}, {-1.0, 11.0}));
  const fe::Ship base = floodline::io::load_ship(write(
      "centre.yaml", R"(ship: {name: centre space, type: cargo, subdivision_length_m: 100, breadth_m: 20}
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - {name: CM, type: dry_cargo, mesh: centre.off}
  - {name: WP, type: dry_cargo, box: {x_m: [40, 60], y_m: [7, 10], z_m: [0, 10]}}
loadcases:
  - {name: DS, displacement_t: 6000, lcg_m: 50, tcg_m: 0, vcg_m: 5.0}
subdivision:
  zones_x_m: [0, 40, 60, 100]
  initial_conditions: {ds: DS, dp: DS, dl: DS}
)"));
  const fe::Ship moved =
      fe::apply_study(base, {plane("wing", fe::PlaneKind::longitudinal_bulkhead, 7, 6, 9, 2, 2)}, {8.0});
  for (const Eigen::Vector3d& v : moved.compartments[0].own_mesh->vertices)
    EXPECT_TRUE(v.y() == 8.0 || v.y() == -7.5) << v.transpose();
  EXPECT_EQ(moved.compartments[1].region.y_m[0], 8.0);
}

TEST(StudySweep, GridListAndLatinHypercubeAreDeterministic) {
  const std::vector<fe::StudyParameter> ps = {plane("a", fe::PlaneKind::transverse_bulkhead, 50, 40, 60),
                                              plane("b", fe::PlaneKind::deck, 1.2, 1.0, 2.0)};
  fe::SweepSpec grid;
  grid.grid = {{"a", 3}, {"b", 2}};
  const auto g = fe::sweep_points(ps, grid);
  ASSERT_EQ(g.size(), 6u);
  EXPECT_EQ(g[0], (std::vector<double>{40, 1.0}));
  EXPECT_EQ(g[1], (std::vector<double>{40, 2.0}));
  EXPECT_EQ(g[5], (std::vector<double>{60, 2.0}));
  fe::SweepSpec list;
  list.kind = fe::SweepSpec::Kind::list;
  list.list = {{{"a", 44.0}}, {{"b", 1.5}}};
  const auto l = fe::sweep_points(ps, list);
  EXPECT_EQ(l[0], (std::vector<double>{44, 1.2}));
  EXPECT_EQ(l[1], (std::vector<double>{50, 1.5}));
  list.list = {{{"c", 1.0}}};
  EXPECT_THROW(fe::sweep_points(ps, list), floodline::InputError);
  fe::SweepSpec lhs;
  lhs.kind = fe::SweepSpec::Kind::lhs;
  lhs.lhs_samples = 50;
  lhs.lhs_seed = 7;
  const auto h1 = fe::sweep_points(ps, lhs), h2 = fe::sweep_points(ps, lhs);
  EXPECT_EQ(h1, h2);
  // Latin: each of the 50 strata of each parameter holds exactly one sample.
  for (std::size_t k = 0; k < ps.size(); ++k) {
    std::vector<int> count(50, 0);
    for (const auto& v : h1) {
      const double u = (v[k] - ps[k].lower_m) / (ps[k].upper_m - ps[k].lower_m);
      ASSERT_GE(u, 0.0);
      ASSERT_LT(u, 1.0);
      ++count[static_cast<std::size_t>(u * 50)];
    }
    for (int c : count) EXPECT_EQ(c, 1);
  }
  lhs.lhs_seed = 8;
  EXPECT_NE(fe::sweep_points(ps, lhs), h1);
}

TEST_F(StudyBarge, WrittenVariantReadsBackToTheSameIndex) {
  const std::vector<fe::StudyParameter> ps = {plane("bhd50", fe::PlaneKind::transverse_bulkhead, 50, 40, 60),
                                              plane("tanktop", fe::PlaneKind::deck, 1.2, 0.8, 1.6)};
  const std::vector<double> values = {47.123456789012345, 1.0987654321};
  const fe::Ship v = fe::apply_study(*ship_, ps, values);
  const auto out = ft::temp_dir("study_write") / "variant.yaml";
  floodline::io::write_ship_variant(ship_->source_path, *ship_, v, out.string());
  const fe::Ship again = floodline::io::load_ship(out.string());
  expect_same_index(index_of(v), index_of(again));
}

TEST_F(StudyBarge, StudyFileErrorsNameTheirLine) {
  const std::string ship = ship_->source_path;
  auto error_of = [&](const std::string& text) {
    try {
      floodline::io::read_study(write("s.yaml", text), *ship_, ship);
    } catch (const floodline::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("parameters:\n  - {name: b, transverse_bulkhead: {x_m: 33}, range_m: [30, 36]}\n"
                     "sweep: {grid: {b: 3}}\n")
                .find("s.yaml:2"),
            std::string::npos);
  EXPECT_NE(error_of("parameters:\n  - {name: b, transverse_bulkhead: {x_m: 50}, range_m: [40, 60]}\n"
                     "sweep: {grid: {c: 3}}\n")
                .find("'c' is not a parameter"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          "ship: other.yaml\nparameters:\n  - {name: b, transverse_bulkhead: {x_m: 50}, range_m: [40, 60]}\n"
          "sweep: {grid: {b: 3}}\n")
          .find("the study is for"),
      std::string::npos);
  EXPECT_NE(error_of("parameters:\n  - {name: b, transverse_bulkhead: {x_m: 50}, range_m: [52, 60]}\n"
                     "sweep: {grid: {b: 3}}\n")
                .find("outside range_m"),
            std::string::npos);
  const fe::Study ok = floodline::io::read_study(
      write(
          "ok.yaml",
          "ship: barge.yaml\nparameters:\n  - {name: b, transverse_bulkhead: {x_m: 50}, range_m: [40, 60]}\n"
          "sweep: {lhs: {samples: 4, seed: 3}}\noptimise: {minimise: b, subject_to: [passes]}\n"),
      *ship_, ship);
  EXPECT_EQ(ok.parameters.size(), 1u);
  EXPECT_TRUE(ok.optimise->subject_to_passes);
}

TEST_F(StudyBarge, OptimiserStaysInBoundsAndIsDeterministic) {
  fe::Study st;
  st.parameters = {plane("bhd50", fe::PlaneKind::transverse_bulkhead, 50, 40, 60)};
  fe::OptimiseSpec o;
  o.objective = fe::Objective::maximise_attained_index;
  o.max_evaluations = 6;
  st.optimise = o;
  fr::FloodingCache cache;
  const fe::OptimiseResult a = fe::optimise_study(*ship_, st, &cache, {});
  ASSERT_TRUE(a.found);
  EXPECT_LE(a.history.size(), 6u);
  for (const auto& p : a.history) {
    EXPECT_GE(p.values[0], 40.0);
    EXPECT_LE(p.values[0], 60.0);
    EXPECT_LE(p.attained_index, a.best.attained_index);
  }
  const fe::OptimiseResult b = fe::optimise_study(*ship_, st, nullptr, {});
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t k = 0; k < a.history.size(); ++k) {
    EXPECT_EQ(a.history[k].values, b.history[k].values);
    EXPECT_EQ(a.history[k].attained_index, b.history[k].attained_index);
  }
}

TEST(IndexOfTheCargoShip, ScreenedCurvesGiveTheFiguresOfConvergedOnes) {
  // The example cargo ship (hull mesh, 61 compartments, slack tanks, openings that end ranges): the index
  // with its GZ points screened (IndexOptions::screen_gz_points, the default) against every point
  // converged. θe comes from the same equilibrium; GZmax is a converged point's in both, so within twice
  // the solver's lever tolerance; a range that an opening ends is interpolated between converged points'
  // heights (their planes within the tolerances: 10⁻⁷° covers it); A and s to round-off. Measured
  // 2026-12-17: A identical, GZmax 9.2·10⁻¹² m, range 1.8·10⁻¹¹°, s 3.2·10⁻¹⁴.
  const fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  fr::IndexOptions screened, converged;
  converged.screen_gz_points = false;
  const fr::IndexResult a = fe::subdivision_index(ship, std::nullopt, screened);
  const fr::IndexResult b = fe::subdivision_index(ship, std::nullopt, converged);
  const double lever_tol =
      floodline::hull::EquilibriumOptions{}.lever_tolerance_m * ship.hull.particulars().length_m;
  EXPECT_NEAR(a.attained_index, b.attained_index, 1e-12);
  const int short_ranges = ft::expect_same_figures(a, b, 2 * lever_tol, 1e-7, 1e-12);
  EXPECT_GT(short_ranges, 0)
      << "some range should end before 16° (an opening or GZ vanishing) for the comparison to mean much";
}
