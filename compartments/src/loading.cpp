#include "floodline/compartments/loading.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "floodline/base/error.hpp"

namespace floodline::compartments {

double tank_fill_volume_m3(const Compartment& tank, FillKind kind, double value, const std::string& where) {
  if (!std::isfinite(value) || value < 0)
    throw InputError(where, "tank fill must be a non-negative number", "give a fraction, volume or sounding");
  double v = 0.0;
  switch (kind) {
    case FillKind::fraction:
      if (value > 1.0 + 1e-12)
        throw InputError(where,
                         "tank '" + tank.name + "' is overfilled: fraction " + std::to_string(value) + " > 1",
                         "give a fill fraction between 0 and 1");
      v = value * tank.volume_m3;
      break;
    case FillKind::volume_m3:
      v = value;
      break;
    case FillKind::sounding_m: {
      const double z = tank.bounds.z_m[0] + value;
      if (z > tank.bounds.z_m[1] + 1e-9)
        throw InputError(where,
                         "tank '" + tank.name + "' is overfilled: sounding " + std::to_string(value) +
                             " m is above its top (" + short_number(tank.bounds.z_m[1] - tank.bounds.z_m[0]) +
                             " m)",
                         "give a sounding within the tank's height");
      v = hull::integrate_immersed(tank.geometry, Eigen::Vector3d(0, 0, 1), z).volume_m3;
      break;
    }
  }
  if (v > tank.volume_m3 * (1.0 + 1e-9))
    throw InputError(where,
                     "tank '" + tank.name + "' is overfilled: " + std::to_string(v) + " m³ in " +
                         std::to_string(tank.volume_m3) + " m³",
                     "give a volume within the tank's");
  return std::min(v, tank.volume_m3);
}

hull::MassProperties fixed_mass(const LoadingCondition& lc) {
  double m = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const MassItem& it : lc.items) {
    m += it.mass_t;
    moment += it.mass_t * it.centre_m;
  }
  return {m, m > 0 ? Eigen::Vector3d(moment / m) : Eigen::Vector3d::Zero()};
}

hull::FloatingBody intact_body(const hull::Hull& hull, const std::vector<Compartment>& compartments,
                               const LoadingCondition& lc) {
  hull::FloatingBody b;
  b.hull = &hull;
  b.fixed = fixed_mass(lc);
  for (const TankFill& f : lc.tanks)
    if (f.volume_m3 > 0)
      b.liquids.push_back({&compartments.at(f.tank).geometry, f.volume_m3, f.density_t_per_m3});
  return b;
}

std::vector<Eigen::Vector3d> upright_liquid_surfaces(const std::vector<Compartment>& compartments,
                                                     const LoadingCondition& lc) {
  std::vector<Eigen::Vector3d> points;
  points.reserve(lc.tanks.size());
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  for (const TankFill& f : lc.tanks) {
    Eigen::Vector3d p = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    if (f.volume_m3 > 0) {
      const hull::LiquidState st =
          hull::level_liquid({&compartments.at(f.tank).geometry, f.volume_m3, f.density_t_per_m3}, up,
                             std::numeric_limits<double>::quiet_NaN());
      const double a = st.integrals.waterplane_area_m2;
      if (a > 0) p = st.integrals.waterplane_moment_m3 / a;  // pressed full: no free surface, no hint
    }
    points.push_back(p);
  }
  return points;
}

LoadingSummary summarize_loading(const hull::Hull& hull, const std::vector<Compartment>& compartments,
                                 const LoadingCondition& lc, const hull::Environment& env) {
  const hull::FloatingBody b = intact_body(hull, compartments, lc);
  LoadingSummary s;
  s.displacement_t = b.displacement_t();
  s.centre_of_gravity_m = b.centre_of_gravity_m(Eigen::Vector3d(0, 0, 1));
  s.equilibrium = hull::solve_equilibrium(b, env);
  s.free_surface_moment_tm = s.equilibrium.free_surface_moment_tm;
  if (s.equilibrium.status == hull::EquilibriumStatus::converged)
    s.deck_freeboard_m = hull::deck_freeboard(hull, s.equilibrium.attitude).least_m;
  return s;
}

}  // namespace floodline::compartments
