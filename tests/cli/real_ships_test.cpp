// A naval architect's own ship through the command line (issue: real meshes, conventions, strict ship
// files, an index that reads true): one test per finding of the new users' trial.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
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
