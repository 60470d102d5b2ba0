#include "floodline/regulations/intact.hpp"

#include <algorithm>
#include <cmath>

#include "floodline/base/constants.hpp"

namespace floodline::regulations {

namespace {

// ∫ GZ dθ (m·rad) from a to b by the trapezoidal rule on the points, the ends interpolated.
double area(const std::vector<double>& h, const std::vector<double>& g, double a, double b) {
  double s = 0.0;
  for (std::size_t i = 1; i < h.size(); ++i) {
    const double lo = std::max(a, h[i - 1]), hi = std::min(b, h[i]);
    if (!(hi > lo)) continue;
    auto at = [&](double x) { return g[i - 1] + (g[i] - g[i - 1]) * (x - h[i - 1]) / (h[i] - h[i - 1]); };
    s += 0.5 * (at(lo) + at(hi)) * (hi - lo) * kRadPerDeg;
  }
  return s;
}

double interpolate(const std::vector<double>& h, const std::vector<double>& g, double x) {
  for (std::size_t i = 1; i < h.size(); ++i)
    if (x <= h[i]) return g[i - 1] + (g[i] - g[i - 1]) * (x - h[i - 1]) / (h[i] - h[i - 1]);
  return g.back();
}

}  // namespace

std::vector<IntactCriterion> is_code_general_criteria(const std::vector<double>& heel_deg,
                                                      const std::vector<double>& gz_m, double gm_m,
                                                      std::optional<double> downflooding_deg) {
  std::vector<IntactCriterion> out;
  const double last = heel_deg.empty() ? 0.0 : heel_deg.back();
  const double limit40 = std::min(40.0, downflooding_deg.value_or(40.0));
  auto add = [&](const char* clause, const char* what, const char* unit, double v, double req, bool shown) {
    out.push_back({clause, what, unit, v, req, shown && v >= req});
  };
  const bool n = heel_deg.size() >= 2;
  add("IS Code 2008, A 2.2.1", "area under GZ, 0° to 30°", "m·rad", n ? area(heel_deg, gz_m, 0, 30) : 0,
      0.055, last >= 30);
  add("IS Code 2008, A 2.2.1", "area under GZ, 0° to 40° (or θf)", "m·rad",
      n ? area(heel_deg, gz_m, 0, limit40) : 0, 0.09, last >= limit40);
  add("IS Code 2008, A 2.2.1", "area under GZ, 30° to 40° (or θf)", "m·rad",
      n ? area(heel_deg, gz_m, 30, limit40) : 0, 0.03, last >= limit40);
  double gz30 = 0.0, gzmax = -1e9, at_max = 0.0;
  for (std::size_t i = 0; i < heel_deg.size(); ++i) {
    if (heel_deg[i] >= 30.0 && gz_m[i] > gz30) gz30 = gz_m[i];
    if (gz_m[i] > gzmax) {
      gzmax = gz_m[i];
      at_max = heel_deg[i];
    }
  }
  if (n && last >= 30) gz30 = std::max(gz30, interpolate(heel_deg, gz_m, 30.0));
  add("IS Code 2008, A 2.2.2", "GZ at an angle of 30° or more", "m", gz30, 0.20, last >= 30);
  add("IS Code 2008, A 2.2.3", "heel at GZmax", "deg", at_max, 25.0, n);
  add("IS Code 2008, A 2.2.4", "initial GM", "m", gm_m, 0.15, true);
  return out;
}

}  // namespace floodline::regulations
