#include "floodline/engine/plausibility.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "floodline/engine/analysis.hpp"
#include "floodline/hull/hydrostatics.hpp"

namespace floodline::engine {
namespace {

// The draft of the design condition: ds when the subdivision names it, else the heaviest load case.
std::optional<double> design_draft_m(const Ship& ship) {
  const LoadCase* design = nullptr;
  if (ship.subdivision) {
    for (const auto& lc : ship.loadcases)
      if (lc.name == ship.subdivision->ds) design = &lc;
  }
  if (!design) {
    double heaviest = -1.0;
    for (const auto& lc : ship.loadcases) {
      const double m =
          lc.totals ? lc.totals->displacement_t : compartments::fixed_mass(lc.condition).displacement_t;
      if (m > heaviest) {
        heaviest = m;
        design = &lc;
      }
    }
  }
  if (!design) return std::nullopt;
  try {
    const auto s = loading_summary(ship, *design);
    if (s.equilibrium.status != hull::EquilibriumStatus::converged) return std::nullopt;
    return s.equilibrium.waterplane.draft_m;
  } catch (const std::exception&) {
    return std::nullopt;  // the command that uses the load case reports it
  }
}

double level_volume(const Ship& ship, double draft_m) {
  return hull::hydrostatics(ship.hull, {draft_m, 0.0, 0.0}, ship.environment).volume_m3;
}

}  // namespace

std::vector<std::string> hull_plausibility_warnings(const Ship& ship) {
  std::vector<std::string> w;
  const hull::Hull& h = ship.hull;
  const Eigen::Vector3d lo = h.box_min(), hi = h.box_max();
  const double length = hi.x() - lo.x(), breadth = hi.y() - lo.y(), depth = hi.z() - lo.z();
  const std::string& src = ship.hull_description;

  if (std::abs(lo.z()) > std::max(0.01, 0.005 * depth))
    w.push_back(
        fmt::format("hull ({}): the keel (lowest point) is at z = {:.3f} m, not on the baseline z = 0; "
                    "drafts are measured from z = 0: set hull.origin_m (or hull.axes.z if the file's z "
                    "points down)",
                    src, lo.z()));

  const double y_offset = 0.5 * (hi.y() + lo.y());
  const double tcb_total = [&] {
    const auto all = hull::hydrostatics(h, {hi.z() + 1.0, 0.0, 0.0}, ship.environment);
    return all.tcb_m;
  }();
  if (std::abs(y_offset) > 0.005 * breadth || std::abs(tcb_total) > 0.005 * breadth)
    w.push_back(
        fmt::format("hull ({}): not symmetric about the centreline y = 0 (y from {:.3f} to {:.3f} m, "
                    "the volume's centroid at y = {:.3f} m); if the file's centreline is elsewhere, "
                    "set hull.origin_m",
                    src, lo.y(), hi.y(), tcb_total));

  // Upside down: the lower half of the depth fuller than the upper half.
  const double half = lo.z() + 0.5 * depth;
  const double v_low = level_volume(ship, half), v_all = h.total_volume_m3();
  if (v_low > 1.05 * (v_all - v_low))
    w.push_back(
        fmt::format("hull ({}): the lower half of the depth holds more volume ({:.0f} m³) than the "
                    "upper half ({:.0f} m³), as an upside-down hull does; if the file's z axis points "
                    "down, give hull.axes: {{z: down}}",
                    src, v_low, v_all - v_low));

  // The bow at the AP end: the forward 3 % of the hull wider than the aft 3 % by half as much again.
  double aft = 0.0, fwd = 0.0;
  for (const auto& v : h.mesh().vertices) {
    if (v.x() <= lo.x() + 0.03 * length) aft = std::max(aft, std::abs(v.y()));
    if (v.x() >= hi.x() - 0.03 * length) fwd = std::max(fwd, std::abs(v.y()));
  }
  if (fwd > 1.5 * aft && fwd > 0.05 * breadth)
    w.push_back(
        fmt::format("hull ({}): the forward end (x ≈ {:.2f} m) is fuller than the aft end (x ≈ {:.2f} m: "
                    "half-breadths {:.2f} and {:.2f} m): the bow looks as if it were at the AP; x must "
                    "run forward from the AP: if the file's x points aft, give hull.axes: {{x: aft}}",
                    src, hi.x(), lo.x(), fwd, aft));

  // ship.breadth_m (SOLAS B: the greatest moulded breadth at or below the deepest subdivision draught).
  const auto t = design_draft_m(ship);
  double b_hull = breadth;
  std::string basis = "the hull's greatest breadth";
  if (t && *t > lo.z()) {
    b_hull = 0.0;
    for (int k = 1; k <= 40; ++k) {
      const double z = lo.z() + (*t - lo.z()) * k / 40.0;
      b_hull = std::max(b_hull, hull::hydrostatics(h, {z, 0.0, 0.0}, ship.environment).bwl_m);
    }
    basis = fmt::format("the hull's greatest breadth at or below the design draft {:.3f} m", *t);
  }
  if (b_hull > 0 && std::abs(ship.info.breadth_m - b_hull) > 0.01 * b_hull)
    w.push_back(
        fmt::format("ship.breadth_m = {} m differs from {} ({:.3f} m) by {:.1f} %; SOLAS B is the "
                    "greatest moulded breadth at or below the deepest subdivision draught",
                    ship.info.breadth_m, basis, b_hull, 100.0 * (ship.info.breadth_m - b_hull) / b_hull));
  return w;
}

}  // namespace floodline::engine
