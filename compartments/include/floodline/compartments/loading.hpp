#pragma once
// Loading conditions: masses and tank contents, turned into the floating body the hull layer solves.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "floodline/compartments/compartment.hpp"
#include "floodline/hull/equilibrium.hpp"

namespace floodline::compartments {

struct MassItem {
  std::string name;
  double mass_t = 0.0;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
};

// A tank's content. The volume is resolved from a fill fraction, a volume or a sounding by tank_fill().
struct TankFill {
  std::size_t tank = 0;  // index into the compartments
  double volume_m3 = 0.0;
  double density_t_per_m3 = 1.025;
};

struct LoadingCondition {
  std::string name;
  std::vector<MassItem> items;  // lightship, deadweight, solid loads
  std::vector<TankFill> tanks;  // liquids with a free surface
};

enum class FillKind { fraction, volume_m3, sounding_m };
// The liquid volume of `tank` for a fill given as a fraction of its volume, a volume, or a sounding (liquid
// height above the tank's lowest point, ship level). Throws InputError naming `where` when the tank would be
// overfilled or the value is negative.
double tank_fill_volume_m3(const Compartment& tank, FillKind kind, double value, const std::string& where);

// Mass properties of the fixed items alone.
hull::MassProperties fixed_mass(const LoadingCondition& lc);

// Intact floating body of a loading condition.
hull::FloatingBody intact_body(const hull::Hull& hull, const std::vector<Compartment>& compartments,
                               const LoadingCondition& lc);

// A point of each tank's free surface with the ship upright, per entry of lc.tanks (NaN where the tank is
// empty or pressed full): where a damaged equilibrium's liquid levels start (FloodingOptions), since its
// iteration starts upright. The same for every damage case of the condition, so computed once per condition.
std::vector<Eigen::Vector3d> upright_liquid_surfaces(const std::vector<Compartment>& compartments,
                                                     const LoadingCondition& lc);

// Summary of a loading condition at its intact equilibrium.
struct LoadingSummary {
  double displacement_t = 0.0;
  Eigen::Vector3d centre_of_gravity_m = Eigen::Vector3d::Zero();  // liquids level in the ship upright
  double free_surface_moment_tm = 0.0;                            // at the equilibrium
  hull::Equilibrium equilibrium;                                  // GM solid and fluid inside
  // The deck edge's least height above that waterline (hull::deck_freeboard): the intact freeboard to it.
  // Empty without a converged equilibrium or a deck edge.
  std::optional<double> deck_freeboard_m;
};
LoadingSummary summarize_loading(const hull::Hull& hull, const std::vector<Compartment>& compartments,
                                 const LoadingCondition& lc, const hull::Environment& env);

}  // namespace floodline::compartments
