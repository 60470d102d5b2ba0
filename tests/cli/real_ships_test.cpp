// A naval architect's own ship through the command line (issue: real meshes, conventions, strict ship
// files, an index that reads true): one test per finding of the new users' trial.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "cli_run.hpp"
#include "defect_meshes.hpp"
#include "floodline/hull/mesh.hpp"
#include "test_hulls.hpp"

namespace fh = floodline::hull;
namespace ft = floodline::testing;
using json = nlohmann::json;
using ft::run;

namespace {

const std::string kExamples = FLOODLINE_EXAMPLES;

// A folder with ship.yaml whose hull is `mesh` written as STL, plus `hull_extra` keys under hull:.
std::string mesh_ship(const std::string& name, const fh::TriangleMesh& mesh, const std::string& hull_extra,
                      const std::string& file = "hull.stl") {
  const auto dir = ft::temp_dir("real-" + name);
  fh::write_mesh_file(mesh, (dir / file).string());
  std::ofstream((dir / "ship.yaml").string())
      << "ship: {name: " << name << ", breadth_m: 10}\nhull:\n  mesh: " << file << "\n  lpp_m: 100\n"
      << hull_extra;
  return (dir / "ship.yaml").string();
}

double volume_at(const std::string& ship, double draft) {
  const auto r = run("hydrostatics " + ship + " --draft " + std::to_string(draft) + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  return json::parse(r.out)["hydrostatics"][0]["volume_m3"].get<double>();
}

}  // namespace

TEST(RealMeshes, ADefectiveMeshIsRefusedWithItsPlacesAndTheRepairKey) {
  const auto ship = mesh_ship("fold", ft::stem_top_fold(), "");
  const auto r = run("hydrostatics " + ship + " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("hull.stl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("intersects itself"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("at ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1-based"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("repair: true"), std::string::npos) << r.err;
}

TEST(RealMeshes, RepairTrueCarriesEachDefectThroughAndReportsIt) {
  const auto clean = mesh_ship("clean", fh::make_wigley_mesh(ft::wigley_params()), "");
  const double v_clean = volume_at(clean, 6.25);
  for (const auto& [name, mesh] :
       {std::pair{"fold", ft::stem_top_fold()}, std::pair{"flap", ft::centreplane_flap()}}) {
    const auto ship = mesh_ship(std::string("repair-") + name, mesh, "  repair: true\n");
    const auto r = run("hydrostatics " + ship + " --draft 6.25 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("repair: true"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("m³"), std::string::npos) << r.err;  // the volume before and after
    const json j = json::parse(r.out);
    ASSERT_EQ(j["mesh_repair"].size(), 1u) << j.dump(2);
    const json& rep = j["mesh_repair"][0];
    EXPECT_FALSE(rep["changes"].empty());
    EXPECT_GT(rep["volume_after_m3"].get<double>(), 0.0);
    EXPECT_FALSE(j["warnings"].empty());
    // The defects are above the waterplane or have no area: the submerged hull is the clean one.
    EXPECT_NEAR(j["hydrostatics"][0]["volume_m3"].get<double>(), v_clean, 1e-9 * v_clean) << name;
  }
}

TEST(RealMeshes, OverlappingHalvesGoThroughAsTheBox) {
  const auto ship = mesh_ship("halves", ft::two_halves(), "  repair: true\n", "halves.off");
  const auto r = run("hydrostatics " + ship + " --draft 6 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["mesh_repair"][0]["components_united"].get<int>(), 1);
  EXPECT_NEAR(j["hydrostatics"][0]["volume_m3"].get<double>(), 100.0 * 20.0 * 6.0, 1e-6);
}

TEST(RealMeshes, UnitsAxesAndOriginBringAFileIntoShipAxes) {
  // The container ship's mesh: z down and y to starboard; here also millimetres and x aft from the FP.
  fh::TriangleMesh file = fh::make_wigley_mesh(ft::wigley_params());
  for (auto& v : file.vertices) v = Eigen::Vector3d(100.0 - v.x(), -v.y(), 10.0 - v.z()) * 1000.0;
  for (auto& t : file.triangles) std::swap(t[1], t[2]);
  const auto ship = mesh_ship(
      "frame", file, "  units: mm\n  axes: {x: aft, y: starboard, z: down}\n  origin_m: [100, 0, 10]\n",
      "hull.off");  // OFF keeps 17 digits; binary STL rounds to float
  const auto clean = mesh_ship("frame-clean", fh::make_wigley_mesh(ft::wigley_params()), "", "hull.off");
  const auto a = run("hydrostatics " + clean + " --draft 5 --heel 10 --json");
  const auto b = run("hydrostatics " + ship + " --draft 5 --heel 10 --json");
  ASSERT_EQ(b.status, 0) << b.err;
  const json ja = json::parse(a.out)["hydrostatics"][0], jb = json::parse(b.out)["hydrostatics"][0];
  for (const char* key : {"volume_m3", "lcb_m", "tcb_m", "kb_m", "kmt_m", "waterplane_area_m2"})
    EXPECT_NEAR(jb[key].get<double>(), ja[key].get<double>(), 1e-9 * (1 + std::abs(ja[key].get<double>())))
        << key;
  EXPECT_EQ(b.err.find("re-oriented"), std::string::npos) << b.err;  // the mirror kept the normals outward
}

TEST(RealMeshes, FrameKeysAreCheckedAndBelongToMeshes) {
  const auto bad_unit = mesh_ship("unit", fh::make_wigley_mesh(ft::wigley_params()), "  units: inch\n");
  auto r = run("hydrostatics " + bad_unit + " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("hull.units"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("m, mm or ft"), std::string::npos) << r.err;
  const auto bad_axis =
      mesh_ship("axis", fh::make_wigley_mesh(ft::wigley_params()), "  axes: {z: sideways}\n");
  r = run("hydrostatics " + bad_axis + " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("hull.axes.z"), std::string::npos) << r.err;
  const auto box = ft::temp_dir("real-boxrepair") / "ship.yaml";
  std::ofstream(box)
      << "ship: {name: b, breadth_m: 20}\nhull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
         "  repair: true\n";
  r = run("hydrostatics " + box.string() + " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("mesh file only"), std::string::npos) << r.err;
}

namespace {

// A ship file around a mesh with the given ship.breadth_m; returns stderr of `hydrostatics --draft 4`.
ft::CliRun hydrostatics_of(const std::string& name, const fh::TriangleMesh& mesh, double breadth_m,
                           const std::string& hull_extra = "") {
  const auto dir = ft::temp_dir("plaus-" + name);
  fh::write_mesh_file(mesh, (dir / "hull.off").string());
  std::ofstream((dir / "ship.yaml").string())
      << "ship: {name: " << name << ", breadth_m: " << breadth_m << "}\nhull:\n  mesh: hull.off\n"
      << hull_extra;
  return run("hydrostatics " + (dir / "ship.yaml").string() + " --draft 4 --json");
}

fh::TriangleMesh mirrored(fh::TriangleMesh m, const Eigen::Vector3d& scale, const Eigen::Vector3d& shift) {
  for (auto& v : m.vertices) v = v.cwiseProduct(scale) + shift;
  if (scale.prod() < 0)
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

}  // namespace

TEST(HullPlausibility, AShipInShipAxesGivesNoWarning) {
  const auto transom = fh::loft_stations(ft::transom_stations());
  const double transom_breadth = 2.0 * fh::Hull(transom, fh::particulars_from_extent(transom)).box_max().y();
  for (const auto& [mesh, b] :
       {std::pair{fh::make_wigley_mesh(ft::wigley_params()), 10.0}, std::pair{transom, transom_breadth}}) {
    const auto r = hydrostatics_of("good", mesh, b);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_TRUE(json::parse(r.out)["warnings"].empty());
  }
}

TEST(HullPlausibility, UpsideDownBowAftKeelOffAndAsymmetryAreWarned) {
  const fh::TriangleMesh wigley = fh::make_wigley_mesh(ft::wigley_params());
  struct Case {
    std::string name, expect;
    fh::TriangleMesh mesh;
    double breadth;
  };
  const std::vector<Case> cases = {
      {"upside-down", "upside-down", mirrored(wigley, {1, -1, -1}, {0, 0, 10}), 10},
      {"bow-aft", "bow looks as if it were at the AP",
       mirrored(fh::loft_stations(ft::transom_stations()), {-1, -1, 1}, {120, 0, 0}), 16.0},
      {"keel", "not on the baseline", ft::translated(wigley, {0, 0, -2}), 10},
      {"asymmetric", "not symmetric", ft::translated(wigley, {0, 1.5, 0}), 10},
      {"breadth", "ship.breadth_m = 11", wigley, 11},
  };
  for (const auto& c : cases) {
    const auto r = hydrostatics_of(c.name, c.mesh, c.breadth);
    ASSERT_EQ(r.status, 0) << c.name << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.name << ": " << r.err;
    const json j = json::parse(r.out);
    ASSERT_FALSE(j["warnings"].empty()) << c.name;
    EXPECT_NE(j["warnings"].dump().find(c.expect), std::string::npos) << c.name;
  }
  // The fix the warning names: the upside-down file with axes {z: down} and its origin is a good hull.
  const auto fixed = hydrostatics_of("upside-down-fixed", mirrored(wigley, {1, 1, -1}, {0, 0, 10}), 10,
                                     "  axes: {z: down}\n  origin_m: [0, 0, 10]\n");
  ASSERT_EQ(fixed.status, 0) << fixed.err;
  EXPECT_EQ(fixed.err.find("warning"), std::string::npos) << fixed.err;
}

TEST(FormCoefficients, AreOnLwlAndBwlForAFlaredPrism) {
  // A V-section prism 50 m long, 12 m wide at the deck 8 m above the keel: at any draft T the waterline
  // breadth is 12 T/8 and Cb = Cm = 1/2, Cp = Cwp = 1 exactly on (Lwl, Bwl, T); on the mesh's bounding box
  // Cb would be T/16.
  std::vector<fh::Station> st(2);
  for (int i = 0; i < 2; ++i) st[static_cast<std::size_t>(i)] = {50.0 * i, {0.0, 8.0}, {0.0, 6.0}};
  const auto r = hydrostatics_of("prism", fh::loft_stations(st), 6.0);
  ASSERT_EQ(r.status, 0) << r.err;
  const json h = json::parse(r.out)["hydrostatics"][0];
  EXPECT_NEAR(h["bwl_m"].get<double>(), 6.0, 1e-12);
  EXPECT_NEAR(h["lwl_m"].get<double>(), 50.0, 1e-12);
  EXPECT_NEAR(h["cb"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(h["cm"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(h["cp"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(h["cwp"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(h["coefficients_basis"]["length"], "Lwl");  // no lpp_m given
  EXPECT_EQ(h["coefficients_basis"]["breadth"], "Bwl");
}

TEST(FormCoefficients, BasisIsLppWhereTheShipFileGivesIt) {
  const auto ship = mesh_ship("lpp", fh::make_wigley_mesh(ft::wigley_params()), "", "hull.off");
  const auto r = run("hydrostatics " + ship + " --draft 3.125 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json h = json::parse(r.out)["hydrostatics"][0];
  EXPECT_EQ(h["coefficients_basis"]["length"], "Lpp");
  // Wigley at T = 3.125 m, a waterline of the mesh (design draft 6.25 m): Bwl = B (1 − (3.125/6.25)²)
  // exactly on the polyhedron, and Cb = ∇/(L Bwl T).
  const double bwl = 10.0 * (1.0 - std::pow(3.125 / 6.25, 2));
  EXPECT_NEAR(h["bwl_m"].get<double>(), bwl, 1e-9);
  EXPECT_NEAR(h["cb"].get<double>(), h["volume_m3"].get<double>() / (100.0 * bwl * 3.125), 1e-12);
  const auto text = run("hydrostatics " + ship + " --draft 3");
  EXPECT_NE(text.out.find("form coefficients on Lpp = 100 m and the waterline breadth Bwl"),
            std::string::npos)
      << text.out;
}

TEST(Conventions, KnFloatsGAboveTheLevelLcb) {
  // The cargo ship's ends differ, so its trimmed and level LCBs differ: the default LCG must be the LCB of
  // the level ship at that displacement, which `hydrostatics` gives at the level draft.
  const std::string ship = kExamples + "/cargo-ship/ship.yaml";
  const json h = json::parse(run("hydrostatics " + ship + " --draft 8 --json").out)["hydrostatics"][0];
  const double disp = h["displacement_t"].get<double>(), lcb = h["lcb_m"].get<double>();
  const auto r = run("kn " + ship + " --displacements " + std::to_string(disp) + " --heel 10 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json row = json::parse(r.out)["cross_curves"][0];
  EXPECT_NEAR(row["lcg_m"].get<double>(), lcb, 1e-5);  // the displacement was printed to 6 decimals
  const auto given = run("kn " + ship + " --displacements " + std::to_string(disp) + " --heel 10 --lcg " +
                         std::to_string(lcb) + " --json");
  EXPECT_NEAR(json::parse(given.out)["cross_curves"][0]["kn"][0]["kn_m"].get<double>(),
              row["kn"][0]["kn_m"].get<double>(), 1e-6);
}

TEST(Conventions, KnOfADisplacementThatSinksTheHullHasNoValue) {
  const std::string box = kExamples + "/box-barge/ship.yaml";
  const auto r = run("kn " + box + " --displacements 25000 --heel 0:30:30 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = json::parse(r.out);  // kept: a range-for over a member of the temporary read freed memory
  for (const auto& p : doc["cross_curves"][0]["kn"]) {
    EXPECT_TRUE(p["kn_m"].is_null());
    EXPECT_EQ(p["status"], "sinks");
  }
  const auto csv = run("kn " + box + " --displacements 25000 --heel 30");
  EXPECT_NE(csv.out.find("25000,30,,,,sinks"), std::string::npos) << csv.out;
}

TEST(Conventions, GzSummariesFollowTheSideOfTheHeelsAskedFor) {
  const std::string box = kExamples + "/box-barge/ship.yaml";
  // Heels to port only: a stable ship's summary is to port, with a positive righting lever and range.
  auto r = run("gz " + box + " --loadcase LC --heel -80:5:0 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_EQ(j["summary_side"], "port");
  // The box is symmetric: to port as to starboard, heels mirrored.
  const json stbd = json::parse(run("gz " + box + " --loadcase LC --heel 0:5:80 --json").out);
  EXPECT_EQ(stbd["summary_side"], "starboard");
  EXPECT_NEAR(j["gz_max_m"].get<double>(), stbd["gz_max_m"].get<double>(), 1e-9);
  EXPECT_GT(j["gz_max_m"].get<double>(), 2.0);
  EXPECT_NEAR(j["heel_at_gz_max_deg"].get<double>(), -stbd["heel_at_gz_max_deg"].get<double>(), 1e-9);
  EXPECT_NEAR(j["range_deg"].get<double>(), stbd["range_deg"].get<double>(), 1e-6);
  EXPECT_GT(j["range_deg"].get<double>(), 70.0);
  // Both sides asked for: both summarised.
  r = run("gz " + box + " --loadcase LC --heel -80:5:80 --json");
  j = json::parse(r.out);
  ASSERT_EQ(j["summaries"].size(), 2u);
  EXPECT_EQ(j["summaries"][0]["side"], "starboard");
  EXPECT_EQ(j["summaries"][1]["side"], "port");
  EXPECT_NEAR(j["summaries"][0]["range_deg"].get<double>(), j["summaries"][1]["range_deg"].get<double>(),
              1e-6);
  const auto text = run("gz " + box + " --loadcase LC --heel -20:10:0");
  EXPECT_NE(text.out.find("to port: GZmax ≥ 1.2341 m at -20.0°, range ≥ 20.00°"), std::string::npos)
      << text.out;
}

TEST(Conventions, AtLargeHeelTheKeelDraftIsReportedBesideTheCentrelineDraft) {
  const std::string box = kExamples + "/box-barge/ship.yaml";
  const auto r = run("gz " + box + " --loadcase LC --heel 0:40:80 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json gz = json::parse(r.out)["gz"];
  // Upright, the keel is the draft; heeled, the lowest point is the bilge corner, 10 m off the centreline,
  // whose depth under a plane through the centreline at the draft is T cos φ + (B/2) sin φ.
  EXPECT_NEAR(gz[0]["keel_draft_m"].get<double>(), gz[0]["draft_m"].get<double>(), 1e-9);
  const double phi = 40.0 * 3.14159265358979323846 / 180.0, t = gz[1]["draft_m"].get<double>();
  EXPECT_NEAR(gz[1]["keel_draft_m"].get<double>(), t * std::cos(phi) + 10.0 * std::sin(phi), 1e-9);
  // On the cargo ship light at 80° the centreline amidships is out of the water (a negative draft there)
  // while the keel's deepest point is still deep.
  const auto c = run("gz " + kExamples + "/cargo-ship/ship.yaml --loadcase DL --heel 80 --json");
  ASSERT_EQ(c.status, 0) << c.err;
  const json p = json::parse(c.out)["gz"][0];
  EXPECT_LT(p["draft_m"].get<double>(), 0.0);
  EXPECT_GT(p["keel_draft_m"].get<double>(), 5.0);
  const auto csv = run("gz " + kExamples + "/cargo-ship/ship.yaml --loadcase DL --heel 80 --csv");
  EXPECT_EQ(csv.out.rfind("heel_deg,gz_m,draft_m,trim_m,status,keel_draft_m\n", 0), 0u) << csv.out;
}

namespace {
std::string ship_text(const std::string& name, const std::string& text) {
  const auto path = ft::temp_dir("strict") / (name + ".yaml");
  std::ofstream(path) << text;
  return path.string();
}
const std::string kBoxShip =
    "ship: {name: b, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
    "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n";
}  // namespace

TEST(StrictShipFiles, ATypoOfARequiredKeyIsBlamedAsATypo) {
  const auto r = run("hydrostatics " +
                     ship_text("typo-required",
                               "ship: {name: b, breadth: 20}\nhull:\n  box: {length_m: 100, breadth_m: 20, "
                               "depth_m: 10}\n") +
                     " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown key 'breadth'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'breadth_m'"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("is missing"), std::string::npos) << r.err;
}

TEST(StrictShipFiles, AnUnknownKeySuggestsTheNearestKnownOne) {
  const auto r = run("hydrostatics " +
                     ship_text("typo-optional",
                               kBoxShip + "compartments:\n  - {name: C, box: {x_m: [0, 10], y_m: [-10, 10], "
                                          "z_m: [0, 10]}, permeabilty: 0.9}\n") +
                     " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown key 'permeabilty'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'permeability'"), std::string::npos) << r.err;
  // A sibling key is not taken for a typo: a missing x_m is reported as missing, y_m (not read yet) being
  // present.
  const auto m = run(
      "hydrostatics " +
      ship_text("sibling", kBoxShip + "compartments:\n  - {name: C, box: {y_m: [-10, 10], z_m: [0, 10]}}\n") +
      " --draft 5");
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("required key 'x_m' is missing"), std::string::npos) << m.err;
}

TEST(StrictShipFiles, AShipFileForHydrostaticsNeedsNoTypeOrLs) {
  const auto r = run("hydrostatics " +
                     ship_text("minimal",
                               "ship: {name: b, breadth_m: 20}\nhull:\n  box: {length_m: 100, breadth_m: 20, "
                               "depth_m: 10}\n") +
                     " --draft 5");
  EXPECT_EQ(r.status, 0) << r.err;
  // The subdivision analyses say what they need.
  const auto idx =
      run("index " + ship_text("minimal-index",
                               "ship: {name: b, breadth_m: 20}\nhull:\n  box: {length_m: 100, "
                               "breadth_m: 20, depth_m: 10}\nloadcases:\n  - {name: L, displacement_t: "
                               "10000, lcg_m: 50, tcg_m: 0, vcg_m: 5}\nsubdivision:\n  zones_x_m: [0, 50, "
                               "100]\n  initial_conditions: {ds: L, dp: L, dl: L}\n"));
  EXPECT_EQ(idx.status, 2);
  EXPECT_NE(idx.err.find("ship.type is not given"), std::string::npos) << idx.err;
}

TEST(IndexReadsTrue, EveryColumnMeansWhatItsHeadingSays) {
  const std::string ship = kExamples + "/cargo-ship/ship.yaml";
  const auto r = run("index " + ship + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  double a[3] = {0, 0, 0};
  const char* names[3] = {"ds", "dp", "dl"};
  std::set<std::string> verdicts;
  for (const auto& c : j["cases"]) {
    // s is the case's s over its vertical levels, Σ (v_m − v_m-1) s_min,m ...
    double s = 0, v_prev = 0;
    for (const auto& l : c["levels"]) {
      s += (l["v"].get<double>() - v_prev) * l["s_min"].get<double>();
      v_prev = l["v"].get<double>();
    }
    EXPECT_NEAR(c["s"].get<double>(), s, 1e-15);
    // ... and the contribution is w·p·s, w = ½ for a side of a mean-of-sides case, what A_c sums.
    const double w = c["side"] == "both" ? 1.0 : 0.5;
    EXPECT_NEAR(c["contribution"].get<double>(), w * c["p"].get<double>() * s, 1e-15);
    for (int k = 0; k < 3; ++k) {
      if (c["draught"] == names[k]) a[k] += c["contribution"].get<double>();
    }
    const std::string verdict = c["verdict"];
    verdicts.insert(verdict.substr(0, verdict.find(':')));
    if (c["s"].get<double>() >= 1.0) {
      EXPECT_EQ(verdict, "survives");
    }
    if (c["status"] == "capsizes") {
      EXPECT_EQ(verdict, "capsizes");
    }
  }
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(a[k], j["partial"][names[k]]["index"].get<double>(), 1e-12) << names[k];
  EXPECT_TRUE(verdicts.count("survives") && verdicts.count("s < 1") && verdicts.count("capsizes"));
  // The text table: the heading says what the column holds, a capsized case shows no θe, GZ or range.
  const auto text = run("index " + ship);
  EXPECT_NE(text.out.find("A term"), std::string::npos);
  EXPECT_EQ(text.out.find("p·v·s"), std::string::npos);
  EXPECT_NE(text.out.find("s < 1: heel (K < 1)"), std::string::npos);
  EXPECT_NE(text.out.find("      -        -       -  "), std::string::npos);
}

TEST(IndexReadsTrue, NoOpeningsAndAnOffDefinitionDpAreWarned) {
  // The box barge gives no openings and uses one load case for ds, dp and dl (dp = dl + 0.6 (ds − dl)).
  const std::string box = kExamples + "/box-barge/ship.yaml";
  const auto r = run("index " + box + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("no unprotected or weathertight openings"), std::string::npos) << r.err;
  EXPECT_NE(json::parse(r.out)["warnings"].dump().find("optimistic"), std::string::npos);
  // dp and dl swapped: out of SOLAS order, bad input naming the draughts.
  const auto dir = ft::temp_dir("ic");
  std::ofstream(dir / "ship.yaml")
      << "ship: {name: b, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
         "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
         "compartments:\n  - {name: C1, box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}}\n"
         "loadcases:\n"
         "  - {name: DEEP, displacement_t: 12000, lcg_m: 50, tcg_m: 0, vcg_m: 5}\n"
         "  - {name: MID, displacement_t: 10000, lcg_m: 50, tcg_m: 0, vcg_m: 5}\n"
         "  - {name: LIGHT, displacement_t: 6000, lcg_m: 50, tcg_m: 0, vcg_m: 5}\n"
         "subdivision:\n  zones_x_m: [0, 40, 60, 100]\n  initial_conditions: {ds: DEEP, dp: LIGHT, dl: "
         "MID}\n";
  const auto swapped = run("index " + (dir / "ship.yaml").string());
  EXPECT_EQ(swapped.status, 2);
  EXPECT_NE(swapped.err.find("out of order"), std::string::npos) << swapped.err;
  EXPECT_NE(swapped.err.find("dp = 2.9268 m (load case 'LIGHT')"), std::string::npos) << swapped.err;
}

TEST(ShipTables, CompartmentsListsEveryCompartmentWithItsGeometryAndFills) {
  const auto dir = ft::temp_dir("tables");
  std::ofstream(dir / "ship.yaml")
      << kBoxShip
      << "compartments:\n"
         "  - {name: C1, box: {x_m: [40, 60], y_m: [-10, 10], z_m: [2, 10]}, permeability: 0.95}\n"
         "  - {name: T1, type: liquid, box: {x_m: [40, 60], y_m: [0, 10], z_m: [0, 2]}}\n"
         "loadcases:\n"
         "  - {name: HALF, displacement_t: 10000, lcg_m: 50, tcg_m: 0, vcg_m: 5, tanks: [{name: T1, fill: "
         "0.5}]}\n"
         "subdivision:\n  zones_x_m: [0, 20, 40, 60, 80, 100]\n  initial_conditions: {ds: HALF, dp: HALF, "
         "dl: HALF}\n";
  const std::string ship = (dir / "ship.yaml").string();
  const auto r = run("compartments " + ship + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json cs = json::parse(r.out)["compartments"];
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_NEAR(cs[0]["volume_m3"].get<double>(), 20.0 * 20.0 * 8.0, 1e-9);
  EXPECT_NEAR(cs[0]["centroid_m"][2].get<double>(), 6.0, 1e-9);
  EXPECT_EQ(cs[0]["zones"], json({3, 3}));
  EXPECT_EQ(cs[0]["side"], "centre");
  EXPECT_FALSE(cs[0]["tank"].get<bool>());
  EXPECT_EQ(cs[1]["side"], "port");
  EXPECT_EQ(cs[1]["type"], "liquid");
  EXPECT_NEAR(cs[1]["permeability"]["dl"].get<double>(), 0.95, 1e-12);
  EXPECT_NEAR(cs[1]["centroid_m"][1].get<double>(), 5.0, 1e-9);
  ASSERT_EQ(cs[1]["fills"].size(), 1u);
  EXPECT_NEAR(cs[1]["fills"][0]["fill"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(run("compartments " + ship + " --csv").out.rfind("name,type,zones,side,mu_ds", 0), 0u);
  // loadcase: the tank half full holds 200 m³ centred at (50, 5, 0.5); its level surface 20 x 10 m has
  // FSM = ρ l b³/12.
  const auto l = run("loadcase " + ship + " --loadcase HALF --json");
  ASSERT_EQ(l.status, 0) << l.err;
  const json t = json::parse(l.out)["loadcase"]["tanks"][0];
  EXPECT_NEAR(t["volume_m3"].get<double>(), 200.0, 1e-9);
  EXPECT_NEAR(t["lcg_m"].get<double>(), 50.0, 1e-9);
  EXPECT_NEAR(t["tcg_m"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(t["vcg_m"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(t["free_surface_moment_tm"].get<double>(), 1.025 * 20.0 * 1000.0 / 12.0, 1e-6);
  EXPECT_NE(run("loadcase " + ship + " --loadcase HALF").out.find("FSM t·m"), std::string::npos);
}

TEST(ReportANavalArchitectReads, TablesNeutralAbsencesPhysicalAxes) {
  const auto dir = ft::temp_dir("report-na");
  std::filesystem::remove_all(dir / "out");
  const auto r = run("report " + kExamples + "/cargo-ship/ship.yaml -o " + (dir / "out").string() +
                     " --no-index --no-progress");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir / "out" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), {});
  // The arrangement and every loading condition, with tank fills and free-surface moments.
  EXPECT_NE(html.find("Compartments and loading conditions"), std::string::npos);
  EXPECT_NE(html.find("<h3>Load case DP</h3>"), std::string::npos);
  EXPECT_NE(html.find("FSM (t·m)"), std::string::npos);
  // Its windage gives the weather criterion of every load case, its roll: section (bilge keels only) the
  // roll inertia and damping computed from the ship.
  for (const char* lc : {"DS", "DP", "DL"})
    EXPECT_NE(html.find(std::string("id=\"fig-weather_") + lc + "\""), std::string::npos) << lc;
  EXPECT_NE(html.find("area b (at least area a)"), std::string::npos);
  EXPECT_NE(html.find("simplified Ikeda method"), std::string::npos);
  EXPECT_NE(html.find("IS Code roll period"), std::string::npos);
  // A ship without a roll: section (the weather box): said plainly, not as a finding.
  std::filesystem::remove_all(dir / "box");
  ASSERT_EQ(run("report " + std::string(FLOODLINE_TEST_DATA) + "/weather/box.yaml -o " +
                (dir / "box").string() + " --no-progress")
                .status,
            0);
  std::ifstream bin(dir / "box" / "report.html");
  const std::string bhtml((std::istreambuf_iterator<char>(bin)), {});
  EXPECT_NE(bhtml.find("class=\"absent\">The ship file has no roll: section"), std::string::npos);
  EXPECT_EQ(bhtml.find("class=\"note\">The ship file has no roll"), std::string::npos);
  // No negative zero anywhere in the tables.
  EXPECT_EQ(html.find(">-0.0"), std::string::npos);
  EXPECT_EQ(html.find(" -0.00<"), std::string::npos);
  // The KM panel is clipped to the drafts that matter.
  std::ifstream gp(dir / "out" / "figures" / "hydrostatics.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), {});
  EXPECT_NE(script.find("set xrange [0:"), std::string::npos) << script;
  // The ship in waves (#18): level 1 of both failure modes for every load case, GM along the
  // parametric-roll wave with its excitation, GZ in crest and trough, and the wave's points on the chart.
  EXPECT_NE(html.find("<section id=\"waves\">"), std::string::npos);
  for (const char* fig : {"gm_in_waves", "gz_in_waves"})
    EXPECT_NE(html.find(std::string("id=\"fig-") + fig + "\""), std::string::npos) << fig;
  std::ifstream rj(dir / "out" / "report.json");
  const json doc = json::parse(rj);
  ASSERT_EQ(doc["second_generation_level1"].size(), 3u);
  ASSERT_EQ(doc["waves"].size(), 3u);
  for (const auto& w : doc["waves"]) {
    EXPECT_EQ(w["crests"].size(), 20u);
    EXPECT_GT(w["gm_amplitude_m"].get<double>(), 0.0);
    EXPECT_TRUE(w.contains("hill_max_modulus"));
    // GM_m and GM_a are the mean and half range of the crests' GM.
    double lo = 1e9, hi = -1e9, sum = 0;
    for (const auto& c : w["crests"]) {
      lo = std::min(lo, c["gm_m"].get<double>());
      hi = std::max(hi, c["gm_m"].get<double>());
      sum += c["gm_m"].get<double>();
    }
    EXPECT_NEAR(w["gm_mean_m"].get<double>(), sum / 20, 1e-12);
    EXPECT_NEAR(w["gm_amplitude_m"].get<double>(), (hi - lo) / 2, 1e-12);
  }
  std::ifstream wp(dir / "out" / "data" / "wave_operating_points.csv");
  int lines = 0;
  for (std::string line; std::getline(wp, line);) ++lines;
  EXPECT_EQ(lines, 1 + 3);  // header, one point per load case
  std::ifstream is(dir / "out" / "figures" / "ince_strutt.gp");
  const std::string chart((std::istreambuf_iterator<char>(is)), {});
  EXPECT_NE(chart.find("wave_operating_points.csv"), std::string::npos);
}

TEST(ReportANavalArchitectReads, StoppedCurvesAreMarkedAndFullCurvesAreAsked) {
  // The index's curves stop once s is capped: the per-case table marks those GZmax and range as lower
  // bounds (≥, a sentence, a CSV column); --full-curves gives them whole, with the same s.
  const auto dir = ft::temp_dir("report-curves");
  const std::string box = kExamples + "/box-barge/ship.yaml";
  std::string html[2], csv[2];
  for (int full = 0; full < 2; ++full) {
    const auto out = dir / (full ? "full" : "stopped");
    std::filesystem::remove_all(out);
    const auto r =
        run("report " + box + " -o " + out.string() + " --no-progress" + (full ? " --full-curves" : ""));
    ASSERT_EQ(r.status, 0) << r.err;
    std::ifstream h(out / "report.html"), c(out / "data" / "index_cases.csv");
    html[full].assign(std::istreambuf_iterator<char>(h), {});
    csv[full].assign(std::istreambuf_iterator<char>(c), {});
  }
  auto case_table = [](const std::string& h) {  // the per-case table of the index section
    const std::size_t from = h.find("Every damage case");
    return from == std::string::npos ? std::string() : h.substr(from, h.find("</table>", from) - from);
  };
  EXPECT_NE(html[0].find("GZmax and range marked ≥ are lower bounds"), std::string::npos);
  EXPECT_NE(case_table(html[0]).find("<td>≥ "), std::string::npos);
  EXPECT_EQ(html[1].find("GZmax and range marked ≥ are lower bounds"), std::string::npos);
  ASSERT_FALSE(case_table(html[1]).empty());
  EXPECT_EQ(case_table(html[1]).find("<td>≥ "), std::string::npos);
  // The CSV's last column: 1 on stopped rows (every case of the barge stops at 16°), 0 in full.
  std::istringstream a(csv[0]), b(csv[1]);
  std::string la, lb;
  std::getline(a, la);
  std::getline(b, lb);
  EXPECT_NE(la.find(",gz_stopped_at_targets("), std::string::npos) << la;
  int rows = 0, stopped = 0;
  while (std::getline(a, la) && std::getline(b, lb)) {
    ++rows;
    stopped += la.back() == '1' ? 1 : 0;
    EXPECT_EQ(lb.back(), '0') << lb;
  }
  EXPECT_GT(rows, 0);
  EXPECT_GT(stopped, 0);
}

TEST(IndexReadsTrue, ProgressCanBeForcedAndTheTotalTimeIsPrinted) {
  const std::string box = kExamples + "/box-barge/ship.yaml";
  // stderr is a file here, so the bar is drawn only when forced; the total time is printed either way...
  const auto forced = run("index " + box + " --progress");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_NE(forced.err.find("flooding calculations"), std::string::npos) << forced.err;
  EXPECT_NE(forced.err.find("elapsed"), std::string::npos) << forced.err;
  EXPECT_NE(forced.err.find("floodline: index: "), std::string::npos) << forced.err;
  // ... and --no-progress silences both.
  const auto quiet = run("index " + box + " --no-progress");
  EXPECT_EQ(quiet.err.find("floodline: index: "), std::string::npos) << quiet.err;
  EXPECT_EQ(quiet.err.find("elapsed"), std::string::npos) << quiet.err;
  EXPECT_EQ(run("index " + box + " --progress --no-progress").status, 2);
}

TEST(RealMeshes, ANestedHullIsBadInputNotACrash) {
  const auto ship = mesh_ship("nested",
                              ft::joined(ft::grid_box({0, -10, 0}, {100, 10, 10}, {2, 2, 2}),
                                         ft::grid_box({40, -2, 2}, {60, 2, 6}, {1, 1, 1})),
                              "", "hull.off");
  const auto r = run("hydrostatics " + ship + " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("inside another"), std::string::npos) << r.err;
}
