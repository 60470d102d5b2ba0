#include "floodline/engine/inventory.hpp"

#include "floodline/engine/analysis.hpp"
#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/regulations/probabilistic.hpp"

namespace floodline::engine {
namespace {

// The hydrostatics of a compartment's geometry under a level plane holding `volume_m3`.
hull::Hydrostatics level_contents(const hull::Hull& g, double volume_m3) {
  const Eigen::Vector3d up(0.0, 0.0, 1.0);
  const double guess = 0.5 * (g.box_min()[2] + g.box_max()[2]);
  const double z = hull::offset_for_volume(g, up, volume_m3, guess);
  return hull::hydrostatics(g, {z, 0.0, 0.0}, {});
}

}  // namespace

std::vector<TankState> tank_states(const Ship& ship, const LoadCase& lc) {
  std::vector<TankState> out;
  for (const auto& t : lc.condition.tanks) {
    const auto& c = ship.compartments[t.tank];
    TankState s;
    s.compartment = t.tank;
    s.name = c.name;
    s.volume_m3 = t.volume_m3;
    s.fill = c.volume_m3 > 0 ? t.volume_m3 / c.volume_m3 : 0.0;
    s.density_t_per_m3 = t.density_t_per_m3;
    s.mass_t = t.volume_m3 * t.density_t_per_m3;
    if (t.volume_m3 > 0) {
      const hull::Hydrostatics h = level_contents(c.geometry, std::min(t.volume_m3, c.volume_m3));
      s.centroid_m = {h.lcb_m, h.tcb_m, h.kb_m};
      // A full tank has no free surface (its level plane would lie on the tank top).
      const bool full = t.volume_m3 >= c.volume_m3 * (1.0 - 1e-9);
      if (!full && h.status == hull::HydrostaticsStatus::floating)
        s.free_surface_moment_tm = t.density_t_per_m3 * h.it_m4;
    }
    out.push_back(s);
  }
  return out;
}

std::vector<CompartmentInfo> compartment_inventory(const Ship& ship) {
  std::optional<double> ds_draft;
  std::vector<double> zones;
  if (ship.subdivision) {
    zones = ship.subdivision->data.zones_x_m;
    const auto s = loading_summary(ship, ship.loadcase(ship.subdivision->ds));
    if (s.equilibrium.status == hull::EquilibriumStatus::converged)
      ds_draft =
          regulations::draught_at_mid_ls_m(s.equilibrium, ship.hull.particulars(), ship.subdivision->data);
  }
  std::vector<CompartmentInfo> out;
  for (std::size_t i = 0; i < ship.compartments.size(); ++i) {
    const auto& c = ship.compartments[i];
    CompartmentInfo info;
    info.index = i;
    const hull::Hydrostatics all =
        hull::hydrostatics(c.geometry, {c.geometry.box_max()[2] + 1.0, 0.0, 0.0}, {});
    info.centroid_m = {all.lcb_m, all.tcb_m, all.kb_m};
    if (ds_draft) info.placement = compartments::place(c, ship.hull, zones, *ds_draft);
    for (const auto& lc : ship.loadcases)
      for (const auto& t : lc.condition.tanks)
        if (t.tank == i)
          info.fills.push_back({lc.name, c.volume_m3 > 0 ? t.volume_m3 / c.volume_m3 : 0.0, t.volume_m3});
    out.push_back(std::move(info));
  }
  return out;
}

}  // namespace floodline::engine
