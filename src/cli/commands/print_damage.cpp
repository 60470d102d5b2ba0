#include "print_damage.hpp"

#include <fmt/format.h>

#include "../common.hpp"
#include "floodline/base/constants.hpp"
#include "floodline/io/json.hpp"

namespace floodline::cli {

void print_gz_table(const std::vector<hull::GzPoint>& points, double sign) {
  // "draft m" is the waterplane's height at the centreline amidships (negative once the centreline leaves
  // the water at large heel); "keel m" the depth of the hull's lowest point under the waterplane.
  fmt::print("\n{:>10} {:>10} {:>10} {:>10} {:>10}  {}\n", "heel °", "GZ m", "draft m", "keel m", "trim m",
             "status");
  for (const auto& p : points) {
    const bool ok = p.status == hull::EquilibriumStatus::converged;
    fmt::print("{:10.2f} {:10.4f} {:>10} {:>10} {:>10}  {}\n", shown(p.heel_rad * kDegPerRad, 2),
               shown(sign * p.gz_m, 4),
               p.waterplane_defined ? fmt::format("{:.4f}", shown(p.waterplane.draft_m, 4)) : "-",
               ok ? fmt::format("{:.4f}", shown(p.keel_draft_m, 4)) : "-",
               p.waterplane_defined ? fmt::format("{:.4f}", shown(p.waterplane.trim_m, 4)) : "-",
               hull::to_string(p.status));
  }
  fmt::print(
      "(draft: the waterplane at the centreline amidships; keel: the depth of the lowest point of the "
      "hull under it)\n");
}

void print_damage(const compartments::DamageResult& r) {
  const auto& e = r.equilibrium;
  std::string names;
  for (const auto& c : r.compartments) names += (names.empty() ? "" : ", ") + c;
  fmt::print("damage {} ({}): {}\n", r.name, names, compartments::to_string(r.status));
  if (!r.message.empty()) fmt::print("  {}\n", r.message);
  if (!compartments::has_floating_position(r)) return;
  if (e.waterplane_defined)
    fmt::print("  draft {:.4f} m (aft {:.4f}, fwd {:.4f}), heel {:.3f}°, trim {:.4f} m\n",
               e.waterplane.draft_m, e.draft_aft_m, e.draft_fwd_m, shown(e.attitude.heel_rad * kDegPerRad, 3),
               shown(e.waterplane.trim_m, 4));
  else  // on its side or on end: the plane has no draft or trim
    fmt::print("  heel {:.3f}°, trim angle {:.3f}° (no draft or trim: on its side or on end)\n",
               shown(e.attitude.heel_rad * kDegPerRad, 3), e.attitude.trim_angle_rad * kDegPerRad);
  fmt::print(
      "  GM {:.4f} m (lost buoyancy), {:.4f} m (added weight), {:.4f} m (on the intact displacement);"
      " flood water {:.1f} t\n",
      e.gm_m, r.gm_added_weight_m, r.gm_intact_displacement_m, r.flood_water_t);
  if (compartments::has_gz_figures(r.status))  // a capsize at an unstable heel has no GZ curve to describe
    fmt::print("  GZmax {:.4f} m at {:.1f}°, θv {:.2f}° ({}), range {:.2f}°\n", r.gz_max_m,
               r.heel_at_gz_max_rad * kDegPerRad, r.theta_v_rad * kDegPerRad,
               r.theta_v_by_opening
                   ? "opening " + r.theta_v_opening
                   : (r.vanishing_found ? std::string("GZ vanishes") : std::string("end of range")),
               r.range_rad * kDegPerRad);
  for (const auto& o : r.openings)
    if (o.immersed)
      fmt::print("  opening {} ({}) is under water at equilibrium\n", o.name,
                 compartments::to_string(o.kind));
  if (const auto note = io::deck_immersed_note(r)) fmt::print("  {}\n", *note);
}

}  // namespace floodline::cli
