// Ship files: the minimum of interfaces.md loads; every kind of bad input is an InputError that names the
// file, the line or key, and what is wrong.
#include <gtest/gtest.h>

#include <fstream>

#include "floodline/base/error.hpp"
#include "floodline/engine/ship.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/hull/mesh.hpp"
#include "floodline/io/ship_file.hpp"
#include "test_hulls.hpp"

namespace fe = floodline::engine;
namespace fh = floodline::hull;
namespace ft = floodline::testing;

namespace {

const char* kMinimum = R"(ship:
  name: box barge
  type: cargo
  subdivision_length_m: 100
  breadth_m: 20
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - name: C1
    box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}
    permeability: 0.95
loadcases:
  - name: LC
    displacement_t: 10250
    lcg_m: 50
    tcg_m: 0
    vcg_m: 6
damage_cases:
  - name: D1
    compartments: [C1]
subdivision:
  zones_x_m: [0, 20, 40, 60, 80, 100]
  initial_conditions: {ds: LC, dp: LC, dl: LC}
)";

std::string write(const std::string& name, const std::string& text) {
  const auto path = ft::temp_dir("ship-files") / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

// Loads `text` and returns the error message (fails the test when it loads).
std::string error_of(const std::string& name, const std::string& text) {
  const std::string path = write(name, text);
  try {
    floodline::io::load_ship(path);
  } catch (const floodline::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(name), std::string::npos) << "message does not name the file: " << msg;
    EXPECT_NE(msg.find("Fix:"), std::string::npos) << "message does not say how to fix it: " << msg;
    return msg;
  }
  ADD_FAILURE() << name << " loaded without error";
  return "";
}

}  // namespace

TEST(ShipFile, MinimumLoads) {
  const fe::Ship s = floodline::io::load_ship(write("minimum.yaml", kMinimum));
  EXPECT_EQ(s.info.name, "box barge");
  EXPECT_EQ(s.loadcases.size(), 1u);
  EXPECT_EQ(s.compartments.size(), 1u);
  EXPECT_EQ(s.compartments[s.damage_cases[0].compartments[0]].name, "C1");
  ASSERT_TRUE(s.subdivision.has_value());
  EXPECT_EQ(s.subdivision->data.zones_x_m.size(), 6u);
  EXPECT_NEAR(s.hull.total_volume_m3(), 20000.0, 1e-9);
}

TEST(ShipFile, MissingFileAndEmptyFile) {
  EXPECT_THROW(floodline::io::load_ship("/nonexistent/ship.yaml"), floodline::InputError);
  EXPECT_NE(error_of("empty.yaml", "").find("empty"), std::string::npos);
}

// A file the ship file names (a hull's offsets or mesh, a compartment's mesh) that is not there: the error
// names the ship file's line and key, not only the path, and says where it looked (relative to the ship
// file's folder, which a bare `ship.yaml` leaves out of the path).
TEST(ShipFile, MissingReferencedFilesNameTheirKey) {
  const auto dir = ft::temp_dir("ship-files");
  std::string msg = error_of(
      "no-offsets.yaml",
      replace(kMinimum, "  box: {length_m: 100, breadth_m: 20, depth_m: 10}", "  offsets: lines/absent.csv"));
  EXPECT_NE(msg.find("no-offsets.yaml:7 (key hull.offsets)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'lines/absent.csv' does not exist"), std::string::npos) << msg;
  EXPECT_NE(msg.find((dir / "lines" / "absent.csv").string()), std::string::npos) << msg;

  msg = error_of("no-hull-mesh.yaml", replace(kMinimum, "  box: {length_m: 100, breadth_m: 20, depth_m: 10}",
                                              "  mesh: absent.stl"));
  EXPECT_NE(msg.find("no-hull-mesh.yaml:7 (key hull.mesh)"), std::string::npos) << msg;
  EXPECT_NE(msg.find((dir / "absent.stl").string()), std::string::npos) << msg;

  msg = error_of(
      "no-room-mesh.yaml",
      replace(kMinimum, "    box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}", "    mesh: rooms/c1.stl"));
  EXPECT_NE(msg.find("no-room-mesh.yaml:10 (key compartments[0].mesh)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("compartment 'C1'"), std::string::npos) << msg;
  EXPECT_NE(msg.find((dir / "rooms" / "c1.stl").string()), std::string::npos) << msg;
}

// A compartment mesh is drawn in the hull mesh's frame unless it gives its own `units`, `axes` or
// `origin_m` (what a design study's written variant does for a moved mesh): the same room drawn in mm, aft
// to port-down axes, with its own frame, is the room drawn in metres in ship axes.
TEST(ShipFile, ACompartmentMeshMayGiveItsOwnFrame) {
  const auto dir = ft::temp_dir("ship-files");
  // The room in ship axes: x 40…60, |y| ≤ 11, z −1…11 (outward, as make_box_mesh builds it).
  fh::TriangleMesh room = fh::make_box_mesh(20, 22, 12);
  for (auto& v : room.vertices) v += Eigen::Vector3d(40, 0, -1);
  fh::write_mesh_file(room, (dir / "room_m.off").string());
  // The same in mm, with x aft and z down (two flips: the winding stays outward).
  for (auto& v : room.vertices) v = 1000.0 * Eigen::Vector3d(-v.x(), v.y(), -v.z());
  fh::write_mesh_file(room, (dir / "room_mm.off").string());
  const std::string box = "    box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}";
  const fe::Ship metres =
      floodline::io::load_ship(write("room-m.yaml", replace(kMinimum, box, "    mesh: room_m.off")));
  const fe::Ship own = floodline::io::load_ship(
      write("room-mm.yaml", replace(kMinimum, box,
                                    "    mesh: room_mm.off\n    units: mm\n    axes: {x: aft, y: port, z: "
                                    "down}\n    origin_m: [0, 0, 0]")));
  EXPECT_NEAR(metres.compartments[0].volume_m3, 20.0 * 20.0 * 10.0, 1e-9);
  EXPECT_NEAR(own.compartments[0].volume_m3, metres.compartments[0].volume_m3, 1e-9);
  // Beside a box, a frame means nothing: an error at its key.
  const std::string msg = error_of("room-box-units.yaml", replace(kMinimum, box, box + "\n    units: mm"));
  EXPECT_NE(msg.find("compartments[0].units"), std::string::npos) << msg;
  EXPECT_NE(msg.find("applies to a mesh compartment only"), std::string::npos) << msg;
}

TEST(ShipFile, MalformedYamlNamesTheLine) {
  const std::string msg =
      error_of("malformed.yaml", replace(kMinimum, "  breadth_m: 20\n", "  breadth_m: [20\n"));
  EXPECT_NE(msg.find("malformed YAML"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed.yaml:"), std::string::npos) << msg;
}

TEST(ShipFile, UnknownKeyNamesLineAndKey) {
  const std::string msg =
      error_of("unknown.yaml", replace(kMinimum, "    tcg_m: 0\n", "    tcg_m: 0\n    kg_m: 6\n"));
  EXPECT_NE(msg.find("unknown.yaml:17"), std::string::npos) << msg;
  EXPECT_NE(msg.find("loadcases[0].kg_m"), std::string::npos) << msg;
}

TEST(ShipFile, BadValuesNameTheirKey) {
  EXPECT_NE(error_of("negative.yaml", replace(kMinimum, "{length_m: 100", "{length_m: -100"))
                .find("hull.box.length_m"),
            std::string::npos);
  EXPECT_NE(error_of("zero.yaml", replace(kMinimum, "depth_m: 10}", "depth_m: 0}")).find("must be positive"),
            std::string::npos);
  EXPECT_NE(error_of("nan.yaml", replace(kMinimum, "vcg_m: 6", "vcg_m: .nan")).find("vcg_m"),
            std::string::npos);
  EXPECT_NE(error_of("text.yaml", replace(kMinimum, "vcg_m: 6", "vcg_m: six")).find("not a number"),
            std::string::npos);
  EXPECT_NE(error_of("type.yaml", replace(kMinimum, "type: cargo", "type: yacht")).find("ship.type"),
            std::string::npos);
  EXPECT_NE(
      error_of("perm.yaml", replace(kMinimum, "permeability: 0.95", "permeability: 1.5")).find("[0, 1]"),
      std::string::npos);
  EXPECT_NE(
      error_of("missing.yaml", replace(kMinimum, "    displacement_t: 10250\n", "")).find("displacement_t"),
      std::string::npos);
  EXPECT_NE(error_of("twohulls.yaml", replace(kMinimum, "hull:\n", "hull:\n  mesh: hull.stl\n"))
                .find("exactly one"),
            std::string::npos);
  EXPECT_NE(error_of("zones.yaml", replace(kMinimum, "[0, 20, 40, 60, 80, 100]", "[0, 40, 20, 100]"))
                .find("increase"),
            std::string::npos);
  EXPECT_NE(error_of("ic.yaml", replace(kMinimum, "ds: LC,", "ds: LC9,")).find("LC9"), std::string::npos);
  EXPECT_NE(error_of("dc.yaml", replace(kMinimum, "compartments: [C1]", "compartments: [C7]")).find("C7"),
            std::string::npos);
}

const char* kTanks = R"(ship: {name: tanker barge, type: cargo, subdivision_length_m: 100, breadth_m: 20}
hull:
  box: {length_m: 100, breadth_m: 20, depth_m: 10}
compartments:
  - name: T1
    box: {x_m: [40, 60], y_m: [-5, 5], z_m: [1, 4]}
    type: liquid
  - name: W1
    box: {x_m: [60, 80], y_m: [6, 10], z_m: [0, 10]}
    type: void
loadcases:
  - name: SIMPLE
    displacement_t: 10250
    lcg_m: 50
    tcg_m: 0
    vcg_m: 6
    tanks:
      - {name: T1, fill: 0.5, density_t_per_m3: 1.0}
  - name: ITEMS
    lightship: {mass_t: 6000, lcg_m: 50, tcg_m: 0, vcg_m: 6}
    items:
      - {name: cargo, mass_t: 3950, lcg_m: 50, tcg_m: 0, vcg_m: 6}
    tanks:
      - {name: T1, sounding_m: 1.5, density_t_per_m3: 1.0}
damage_cases:
  - name: D1
    compartments: [W1]
openings:
  - name: vent
    position_m: [70, 9, 11]
    kind: unprotected
    leads_to: W1
)";

TEST(ShipFile, LoadCasesWithTanksInBothForms) {
  const fe::Ship s = floodline::io::load_ship(write("tanks.yaml", kTanks));
  ASSERT_EQ(s.loadcases.size(), 2u);
  // The simple form's displacement and centre include the tank contents.
  const auto& simple = s.loadcase("SIMPLE").condition;
  ASSERT_EQ(simple.tanks.size(), 1u);
  EXPECT_NEAR(simple.tanks[0].volume_m3, 300.0, 1e-9);
  const fh::FloatingBody a = floodline::compartments::intact_body(s.hull, s.compartments, simple);
  EXPECT_NEAR(a.displacement_t(), 10250.0, 1e-9);
  EXPECT_LT((a.centre_of_gravity_m({0, 0, 1}) - Eigen::Vector3d(50, 0, 6)).norm(), 1e-9);
  // Lightship + items + tank by sounding: the same condition in the other form.
  const auto& items = s.loadcase("ITEMS").condition;
  const fh::FloatingBody b = floodline::compartments::intact_body(s.hull, s.compartments, items);
  EXPECT_NEAR(b.displacement_t(), 10250.0, 1e-9);
  ASSERT_EQ(s.openings.size(), 1u);
  EXPECT_EQ(s.openings[0].leads_to, 1);
}

TEST(ShipFile, CompartmentAndTankErrors) {
  const std::string t = kTanks;
  EXPECT_NE(
      error_of("outside.yaml", replace(t, "x_m: [60, 80], y_m: [6, 10]", "x_m: [160, 180], y_m: [6, 10]"))
          .find("outside the hull"),
      std::string::npos);
  EXPECT_NE(error_of("overlap.yaml", replace(t, "x_m: [60, 80], y_m: [6, 10]", "x_m: [50, 80], y_m: [4, 10]"))
                .find("overlap"),
            std::string::npos);
  EXPECT_NE(error_of("overfill.yaml", replace(t, "fill: 0.5", "fill: 1.5")).find("overfilled"),
            std::string::npos);
  EXPECT_NE(error_of("sounding.yaml", replace(t, "sounding_m: 1.5", "sounding_m: 4.5")).find("overfilled"),
            std::string::npos);
  EXPECT_NE(error_of("density.yaml",
                     replace(t, "fill: 0.5, density_t_per_m3: 1.0", "fill: 0.5, density_t_per_m3: 0"))
                .find("density"),
            std::string::npos);
  EXPECT_NE(error_of("tankname.yaml", replace(t, "{name: T1, fill", "{name: T9, fill")).find("T9"),
            std::string::npos);
  EXPECT_NE(
      error_of("twofills.yaml", replace(t, "fill: 0.5,", "fill: 0.5, volume_m3: 10,")).find("exactly one"),
      std::string::npos);
  EXPECT_NE(error_of("kind.yaml", replace(t, "kind: unprotected", "kind: porthole")).find("porthole"),
            std::string::npos);
  EXPECT_NE(error_of("spacetype.yaml", replace(t, "type: void", "type: garage")).find("garage"),
            std::string::npos);
  EXPECT_NE(
      error_of("forms.yaml", replace(t, "  - name: ITEMS\n", "  - name: ITEMS\n    displacement_t: 100\n"))
          .find("either"),
      std::string::npos);
}

TEST(ShipFile, UnknownLoadCaseListsTheKnownOnes) {
  const fe::Ship s = floodline::io::load_ship(write("minimum.yaml", kMinimum));
  try {
    s.loadcase("LC2");
    FAIL();
  } catch (const floodline::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("use one of: LC"), std::string::npos) << e.what();
  }
}

TEST(OffsetsCsv, WigleyTableEqualsThePrimitive) {
  fh::WigleyParameters p;
  p.stations = 41;
  p.waterlines = 21;
  // The ship file names the table relatively, from its folder to the table's. temp_dir() appends the
  // process id: the fixed "../floodline-test-offsets/" this used found the table only on a machine where an
  // old run had left that folder (on a new one the test failed).
  const std::filesystem::path dir = ft::temp_dir("offsets");
  std::ofstream csv(dir / "wigley.csv");
  csv.precision(17);
  csv << "x_m,z_m,half_breadth_m\n";
  for (const auto& st : fh::wigley_stations(p))
    for (std::size_t k = 0; k < st.z_m.size(); ++k)
      csv << st.x_m << "," << st.z_m[k] << "," << st.half_breadth_m[k] << "\n";
  csv.close();
  const std::string yaml = replace(replace(kMinimum, "box: {length_m: 100, breadth_m: 20, depth_m: 10}",
                                           "offsets: ../" + dir.filename().string() + "/wigley.csv"),
                                   "  box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}",
                                   "  box: {x_m: [40, 60], y_m: [-5, 5], z_m: [0, 10]}");
  const fe::Ship s = floodline::io::load_ship(
      write("offsets.yaml", replace(yaml, "displacement_t: 10250", "displacement_t: 2847")));
  const fh::Hull primitive(fh::make_wigley_mesh(p), {100, 10, 10, 50});
  const fh::Hydrostatics a = fh::hydrostatics(s.hull, {6.25, 0.2, 0.3}, {});
  const fh::Hydrostatics b = fh::hydrostatics(primitive, {6.25, 0.2, 0.3}, {});
  EXPECT_NEAR(a.volume_m3, b.volume_m3, 1e-9 * b.volume_m3);
  EXPECT_NEAR(a.kb_m, b.kb_m, 1e-9);
  EXPECT_NEAR(a.bmt_m, b.bmt_m, 1e-9);
  EXPECT_NEAR(a.bml_m, b.bml_m, 1e-7);
  EXPECT_NEAR(a.lcf_m, b.lcf_m, 1e-9);
}

TEST(OffsetsCsv, BadTablesNameTheLine) {
  const auto dir = ft::temp_dir("offsets-bad");
  auto err = [&](const std::string& name, const std::string& text) {
    std::ofstream((dir / name).string()) << text;
    try {
      floodline::io::read_offsets_csv((dir / name).string());
    } catch (const floodline::InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << name;
    return std::string();
  };
  EXPECT_NE(err("header.csv", "x,z,y\n0,0,0\n").find("header"), std::string::npos);
  EXPECT_NE(err("order.csv", "x_m,z_m,half_breadth_m\n10,0,0\n10,5,3\n0,0,0\n0,5,3\n").find("order.csv:4"),
            std::string::npos);
  EXPECT_NE(err("z.csv", "x_m,z_m,half_breadth_m\n0,5,0\n0,0,3\n10,0,0\n10,5,3\n").find("z.csv:3"),
            std::string::npos);
  EXPECT_NE(err("nan.csv", "x_m,z_m,half_breadth_m\n0,0,0\n0,nan,3\n10,0,0\n10,5,3\n").find("nan.csv:3"),
            std::string::npos);
  EXPECT_NE(err("text.csv", "x_m,z_m,half_breadth_m\n0,0,0\n0,five,3\n").find("not a number"),
            std::string::npos);
  EXPECT_NE(err("cols.csv", "x_m,z_m,half_breadth_m\n0,0\n").find("expected 3"), std::string::npos);
  EXPECT_NE(err("one.csv", "x_m,z_m,half_breadth_m\n0,0,0\n0,5,3\n").find("at least two"), std::string::npos);
}

TEST(ShipFile, RollAndWindageKeys) {
  // Every roll: key optional; bilge keels, bilge form, amplitude and speed read; windage in either form.
  const fe::Ship s = floodline::io::load_ship(
      write("roll_windage.yaml", std::string(kMinimum) +
                                     "roll:\n  bilge_keels: {length_m: 30, height_m: 0.4}\n  bilge: sharp\n"
                                     "  amplitude_deg: 15\n  speed_m_s: 5\nwindage:\n"
                                     "  profile_m: [[0, 0], [100, 0], [100, 15], [0, 15]]\n"));
  ASSERT_TRUE(s.roll.has_value());
  EXPECT_EQ(s.roll->kxx_m, 0.0);  // not given: computed from the ship
  EXPECT_FALSE(s.roll->damping_given());
  EXPECT_DOUBLE_EQ(s.roll->bilge_keels.area_m2(), 24.0);
  EXPECT_TRUE(s.roll->sharp_bilge);
  EXPECT_EQ(s.roll->amplitude_deg, 15.0);
  EXPECT_EQ(s.roll->speed_m_s, 5.0);
  ASSERT_TRUE(s.windage.has_value());
  EXPECT_EQ(s.windage->profile_m.size(), 4u);
  const fe::Ship e = floodline::io::load_ship(
      write("roll_empty.yaml", std::string(kMinimum) + "roll: {}\n"
                                                       "windage: {area_m2: 900, centroid_z_m: 12}\n"));
  ASSERT_TRUE(e.roll.has_value());
  EXPECT_EQ(e.windage->area_m2, 900.0);
  // Bad values name their key and line.
  EXPECT_NE(
      error_of("bk.yaml", std::string(kMinimum) + "roll:\n  bilge_keels: {length_m: 30}\n").find("height_m"),
      std::string::npos);
  EXPECT_NE(error_of("bilge.yaml", std::string(kMinimum) + "roll:\n  bilge: square\n").find("roll.bilge"),
            std::string::npos);
  EXPECT_NE(
      error_of("amp.yaml", std::string(kMinimum) + "roll:\n  amplitude_deg: 95\n").find("amplitude_deg"),
      std::string::npos);
  EXPECT_NE(
      error_of("w2.yaml", std::string(kMinimum) + "windage:\n  profile_m: [[0, 0], [1, 1]]\n").find("three"),
      std::string::npos);
  EXPECT_NE(error_of("w3.yaml", std::string(kMinimum) + "windage:\n  profile_m: [[0, 0], [1, 1], [2]]\n")
                .find("[x_m, z_m]"),
            std::string::npos);
  EXPECT_NE(error_of("w4.yaml", std::string(kMinimum) + "windage:\n  profile_m: [[0, 0], [1, 1], [2, 2]]\n")
                .find("no area"),
            std::string::npos);
  EXPECT_NE(error_of("w5.yaml", std::string(kMinimum) + "windage: {area_m2: -1, centroid_z_m: 3}\n")
                .find("windage.area_m2"),
            std::string::npos);
  EXPECT_NE(error_of("w6.yaml", std::string(kMinimum) + "windage: {area_m2: 10}\n").find("centroid_z_m"),
            std::string::npos);
}

TEST(ShipFile, CentresOfGravityTheHullCannotCarry) {
  // Issue #19, item 12: an LCG of 5000 m "converged" with a trim of 490 068 m, gm_m: 1e9 solved KG to −10⁹ m,
  // vcg_m: 1000 gave a GM of −990.9 m as an upright equilibrium. Each is bad input naming the load case.
  EXPECT_NE(error_of("lcg.yaml", replace(kMinimum, "lcg_m: 50", "lcg_m: 5000")).find("LCG 5000"),
            std::string::npos);
  EXPECT_NE(error_of("tcg.yaml", replace(kMinimum, "tcg_m: 0", "tcg_m: 30")).find("TCG 30"),
            std::string::npos);
  EXPECT_NE(error_of("vcg.yaml", replace(kMinimum, "vcg_m: 6", "vcg_m: 1000")).find("KG 1000"),
            std::string::npos);
  EXPECT_NE(error_of("gm.yaml", replace(kMinimum, "vcg_m: 6", "gm_m: 1e9")).find("KG"), std::string::npos);
  // Within the hull (a high KG that capsizes is a result, not bad input).
  EXPECT_NO_THROW(floodline::io::load_ship(write("high.yaml", replace(kMinimum, "vcg_m: 6", "vcg_m: 25"))));
}

TEST(ShipFile, LppMustFitTheHull) {
  // Issue #19, item 12: `lpp_m: 1000` on a 100 m hull was accepted (Cb 0.10).
  const std::string base = std::string(kMinimum);
  EXPECT_NE(
      error_of("lpp.yaml", replace(base, "  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n",
                                   "  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n  lpp_m: 1000\n"))
          .find("Lpp 1000"),
      std::string::npos);
  EXPECT_NE(
      error_of("lpp2.yaml", replace(base, "  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n",
                                    "  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n  lpp_m: 20\n"))
          .find("forward perpendicular"),
      std::string::npos);
  EXPECT_NO_THROW(floodline::io::load_ship(
      write("lpp3.yaml", replace(base, "  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n",
                                 "  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n  lpp_m: 96\n"))));
}

TEST(ShipFile, ImmersionLimitsLoadAndTheirErrorsNameTheKey) {
  const std::string with =
      replace(kMinimum, "  initial_conditions: {ds: LC, dp: LC, dl: LC}\n",
              "  initial_conditions: {ds: LC, dp: LC, dl: LC}\n"
              "  immersion_limits:\n"
              "    - {name: route, stages: final, points_m: [[10, 9, 10], [90, -9, 10]]}\n"
              "    - {name: hatch, stages: every, points_m: [[50, 0, 10]]}\n");
  const fe::Ship s = floodline::io::load_ship(write("limits.yaml", with));
  ASSERT_TRUE(s.subdivision.has_value());
  const auto& limits = s.subdivision->data.immersion_limits;
  ASSERT_EQ(limits.size(), 2u);
  EXPECT_EQ(limits[0].name, "route");
  EXPECT_EQ(limits[0].stages, floodline::regulations::ImmersionStages::final_stage);
  ASSERT_EQ(limits[0].points_m.size(), 2u);
  EXPECT_EQ(limits[0].points_m[1], Eigen::Vector3d(90, -9, 10));
  EXPECT_EQ(limits[1].stages, floodline::regulations::ImmersionStages::every_stage);

  const std::string stages = error_of("stages.yaml", replace(with, "stages: every", "stages: all"));
  EXPECT_NE(stages.find("stages.yaml:26"), std::string::npos) << stages;
  EXPECT_NE(stages.find("subdivision.immersion_limits[1].stages"), std::string::npos) << stages;
  EXPECT_NE(stages.find("use final"), std::string::npos) << stages;
  const std::string point = error_of("point.yaml", replace(with, "[[50, 0, 10]]", "[[50, 0]]"));
  EXPECT_NE(point.find("subdivision.immersion_limits[1].points_m[0]"), std::string::npos) << point;
  EXPECT_NE(point.find("[x, y, z]"), std::string::npos) << point;
  EXPECT_NE(error_of("twice.yaml", replace(with, "name: hatch", "name: route")).find("defined twice"),
            std::string::npos);
  EXPECT_NE(error_of("empty.yaml", replace(with, "[[50, 0, 10]]", "[]")).find("non-empty list"),
            std::string::npos);
  EXPECT_NE(error_of("nan.yaml", replace(with, "[[50, 0, 10]]", "[[50, 0, .nan]]")).find("not a number"),
            std::string::npos);
  EXPECT_NE(error_of("key.yaml", replace(with, "stages: every,", "stages: every, leads_to: C1,"))
                .find("unknown key 'leads_to'"),
            std::string::npos);
}
