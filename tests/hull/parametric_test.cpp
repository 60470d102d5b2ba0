// The parametric hull generator against the reference study's Table 2 (the targets and tolerances of the
// reference-ship issue): ∇ ±0.5 %, Cb, Cp, Cm, Cwp ±0.005, KM ±1 %, LCB ±0.9 m, measured on the meshed hull.
#include <gtest/gtest.h>

#include "floodline/base/error.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/hull/parametric.hpp"

namespace fh = floodline::hull;

namespace {
fh::ParametricHullSpec table2() {
  fh::ParametricHullSpec s;
  s.lpp_m = 173;
  s.breadth_m = 26;
  s.depth_m = 15.7;
  s.draft_m = 6.5;
  s.cb = 0.561;
  s.cp = 0.604;
  s.cm = 0.929;
  s.cwp = 0.794;
  s.lcb_m = 78.73;
  s.km_m = 14.08;
  return s;
}
}  // namespace

TEST(ParametricHull, FitsTable2OfTheReferenceStudy) {
  const fh::ParametricHull r = fh::generate_parametric_hull(table2());
  ASSERT_TRUE(r.converged);
  // Measured independently here on the mesh the stations make.
  fh::TriangleMesh mesh = fh::loft_stations(r.stations);
  const fh::MeshCheck check = fh::check_and_orient_mesh(mesh);
  ASSERT_TRUE(check.ok());
  EXPECT_TRUE(check.warnings.empty());
  const fh::Hull hull(mesh, {173, 26, 15.7, 86.5});
  const fh::Hydrostatics h = fh::hydrostatics(hull, {6.5, 0.0, 0.0}, {});
  EXPECT_NEAR(h.volume_m3, 16391.0, 0.005 * 16391.0);
  EXPECT_NEAR(h.cb, 0.561, 0.005);
  EXPECT_NEAR(h.cp, 0.604, 0.005);
  EXPECT_NEAR(h.cm, 0.929, 0.005);
  EXPECT_NEAR(h.cwp, 0.794, 0.005);
  EXPECT_NEAR(h.kmt_m, 14.08, 0.01 * 14.08);
  EXPECT_NEAR(h.lcb_m, 78.73, 0.9);
  EXPECT_NEAR(h.volume_m3, r.volume_m3, 1e-9 * h.volume_m3);
  EXPECT_NEAR(hull.box_max()[2], 15.7, 1e-12);
}

TEST(ParametricHull, InconsistentCoefficientsAreAnInputError) {
  fh::ParametricHullSpec s = table2();
  s.cb = 0.60;  // ≠ Cp·Cm = 0.561
  EXPECT_THROW(fh::generate_parametric_hull(s), floodline::InputError);
  s = table2();
  s.depth_m = 5;
  EXPECT_THROW(fh::generate_parametric_hull(s), floodline::InputError);
  s = table2();
  s.cwp = 0.5;  // below Cp
  EXPECT_THROW(fh::generate_parametric_hull(s), floodline::InputError);
}
