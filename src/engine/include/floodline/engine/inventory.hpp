#pragma once
// What a naval architect checks before any damage case: every compartment and tank as the engine carved
// it (issue: real ships — `floodline compartments`, the tank table of `floodline loadcase`).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "floodline/compartments/compartment.hpp"
#include "floodline/engine/ship.hpp"

namespace floodline::engine {

// A tank's content in one load case, ship upright and level: the liquid's volume, fill (of the moulded
// volume), mass, centroid and free-surface moment ρ·i_t of its level surface (the loading manual's value;
// the equilibrium's free-surface effect comes from the actual surface at heel, loading_summary).
struct TankState {
  std::size_t compartment = 0;
  std::string name;
  double volume_m3 = 0.0, fill = 0.0, density_t_per_m3 = 0.0, mass_t = 0.0;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  double free_surface_moment_tm = 0.0;
};
std::vector<TankState> tank_states(const Ship& ship, const LoadCase& lc);

// One compartment: its geometry's centroid, where it sits in the damage zones (when `subdivision:` is
// given: zones and side at the ds draught), and, if a load case fills it, the fill of each load case.
struct CompartmentInfo {
  std::size_t index = 0;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  std::optional<compartments::Placement> placement;
  struct Fill {
    std::string loadcase;
    double fill = 0.0, volume_m3 = 0.0;
  };
  std::vector<Fill> fills;  // empty: not a tank of any load case
};
std::vector<CompartmentInfo> compartment_inventory(const Ship& ship);

}  // namespace floodline::engine
