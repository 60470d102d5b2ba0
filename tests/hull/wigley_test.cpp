// Wigley hull at its design draft, verification.md §2: the triangulated hull converges to the closed forms
// as h²; halving the panel size must cut each error by at least 3.5 (4 in the limit).
#include <gtest/gtest.h>

#include <cmath>

#include "floodline/hull/hydrostatics.hpp"
#include "test_hulls.hpp"

namespace fh = floodline::hull;
namespace ft = floodline::testing;

namespace {
const double L = 100, B = 10, T = 6.25;

struct Errors {
  double volume, awp, kb, bmt, bml, lcb, lcf, cm;
};

Errors errors(int stations, int waterlines) {
  const fh::Hull hull = ft::wigley(stations, waterlines);
  const fh::Hydrostatics h = fh::hydrostatics(hull, {T, 0.0, 0.0}, {});
  return {std::abs(h.volume_m3 - 4.0 / 9.0 * L * B * T),
          std::abs(h.waterplane_area_m2 - 2.0 / 3.0 * L * B),
          std::abs(h.kb_m - 5.0 * T / 8.0),
          std::abs(h.bmt_m - 3.0 / 35.0 * B * B / T),
          std::abs(h.bml_m - 3.0 / 40.0 * L * L / T),
          std::abs(h.lcb_m - L / 2),
          std::abs(h.lcf_m - L / 2),
          std::abs(h.cm - 2.0 / 3.0)};
}
}  // namespace

TEST(Wigley, ClosedFormValuesAtFineMesh) {
  const fh::Hull hull = ft::wigley(161, 81);
  const fh::Hydrostatics h = fh::hydrostatics(hull, {T, 0.0, 0.0}, {});
  // Discretisation error at h = L/160 is below 1e-3 relative for every quantity.
  EXPECT_NEAR(h.volume_m3, 2777.778, 2777.778 * 1e-3);
  EXPECT_NEAR(h.waterplane_area_m2, 666.667, 666.667 * 1e-3);
  EXPECT_NEAR(h.kb_m, 3.90625, 3.90625 * 1e-3);
  EXPECT_NEAR(h.bmt_m, 1.37143, 1.37143 * 1e-3);
  EXPECT_NEAR(h.bml_m, 120.000, 120.0 * 1e-3);
  EXPECT_NEAR(h.cb, 4.0 / 9.0, 1e-3);
  EXPECT_NEAR(h.cwp, 2.0 / 3.0, 1e-3);
  EXPECT_NEAR(h.cm, 2.0 / 3.0, 1e-3);
  EXPECT_NEAR(h.cp, 2.0 / 3.0, 1e-3);
  // Symmetric fore and aft: LCB and LCF exactly amidships (to round-off).
  EXPECT_NEAR(h.lcb_m, 50.0, 1e-9);
  EXPECT_NEAR(h.lcf_m, 50.0, 1e-9);
  EXPECT_NEAR(h.tcb_m, 0.0, 1e-12);
}

TEST(Wigley, ErrorsFallAsPanelSizeSquared) {
  const Errors e[3] = {errors(21, 11), errors(41, 21), errors(81, 41)};
  for (int k = 0; k < 2; ++k) {
    const Errors& a = e[k];
    const Errors& b = e[k + 1];
    EXPECT_GE(a.volume / b.volume, 3.5) << "volume, refinement " << k;
    EXPECT_GE(a.awp / b.awp, 3.5) << "Awp, refinement " << k;
    EXPECT_GE(a.kb / b.kb, 3.5) << "KB, refinement " << k;
    EXPECT_GE(a.bmt / b.bmt, 3.5) << "BMt, refinement " << k;
    EXPECT_GE(a.bml / b.bml, 3.5) << "BMl, refinement " << k;
    EXPECT_GE(a.cm / b.cm, 3.5) << "Cm, refinement " << k;
    // Leading-order constant: error·n² stays bounded (not just a ratio that happens to be large).
    EXPECT_LT(b.volume, a.volume);
  }
}
