// floodline loadcase SHIP --loadcase LC: the intact condition (masses, tanks, centre of gravity, GM).
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/base/constants.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/engine/inventory.hpp"

namespace floodline::cli {
namespace {

struct LoadcaseOptions {
  std::string ship, loadcase;
  OutputFlags out;
};

int run(const LoadcaseOptions& o) {
  const engine::Ship ship = load_ship(o.ship);
  const engine::LoadCase& lc = ship.loadcase(o.loadcase);
  const compartments::LoadingSummary s = engine::loading_summary(ship, lc);
  const bool answered = s.equilibrium.status == hull::EquilibriumStatus::converged;
  if (o.out.json || o.out.csv) {
    json doc;
    doc["ship"] = ship.info.name;
    const json rec = io::loadcase_json(ship, lc, s);  // the record the Python module returns too
    doc["loadcase"] = rec["loadcase"];
    doc["equilibrium"] = rec["equilibrium"];
    io::add_ship_notes(doc, ship);
    std::cout << doc.dump(2) << "\n";
  } else {
    const auto& e = s.equilibrium;
    fmt::print("{} — load case {}\n", ship.info.name, lc.name);
    fmt::print("{:<28} {:>10} {:>9} {:>9} {:>9}\n", "item", "mass t", "LCG m", "TCG m", "VCG m");
    for (const auto& it : lc.condition.items)
      fmt::print("{:<28} {:10.2f} {:9.3f} {:9.3f} {:9.3f}\n", it.name, it.mass_t, it.centre_m[0],
                 shown(it.centre_m[1], 3), it.centre_m[2]);
    const auto tanks = engine::tank_states(ship, lc);
    for (const auto& t : tanks)
      fmt::print("{:<28} {:10.2f} {:9.3f} {:9.3f} {:9.3f}\n", "tank " + t.name, t.mass_t, t.centroid_m[0],
                 shown(t.centroid_m[1], 3), t.centroid_m[2]);
    fmt::print("{:<28} {:10.2f} {:9.3f} {:9.3f} {:9.3f}\n", "total (liquids level)", s.displacement_t,
               s.centre_of_gravity_m[0], shown(s.centre_of_gravity_m[1], 3), s.centre_of_gravity_m[2]);
    if (!tanks.empty()) {
      fmt::print("\n{:<16} {:>10} {:>7} {:>8} {:>10} {:>9} {:>9} {:>9} {:>10}\n", "tank", "volume m³",
                 "fill %", "ρ t/m³", "mass t", "LCG m", "TCG m", "VCG m", "FSM t·m");
      for (const auto& t : tanks)
        fmt::print("{:<16} {:10.2f} {:7.1f} {:8.3f} {:10.2f} {:9.3f} {:9.3f} {:9.3f} {:10.1f}\n", t.name,
                   t.volume_m3, 100.0 * t.fill, t.density_t_per_m3, t.mass_t, t.centroid_m[0],
                   shown(t.centroid_m[1], 3), t.centroid_m[2], t.free_surface_moment_tm);
      fmt::print(
          "(tank centres with the liquid level and the ship upright; FSM = ρ·i of the level surface)\n\n");
    }
    fmt::print("free-surface moment {:.1f} t·m (at the equilibrium)\n", s.free_surface_moment_tm);
    fmt::print("equilibrium: {}  draft {:.4f} m (aft {:.4f}, fwd {:.4f}), heel {:.3f}°, trim {:.4f} m\n",
               hull::to_string(e.status), e.waterplane.draft_m, e.draft_aft_m, e.draft_fwd_m,
               shown(e.attitude.heel_rad * kDegPerRad, 3), shown(e.waterplane.trim_m, 4));
    fmt::print("GM fluid {:.4f} m, GM solid {:.4f} m, GMl {:.3f} m\n", e.gm_m, e.gm_solid_m, e.gml_m);
    if (s.deck_freeboard_m)
      fmt::print("deck freeboard {:.4f} m (the deck edge's least height above the waterline)\n",
                 *s.deck_freeboard_m);
    if (!e.message.empty()) fmt::print("  {}\n", e.message);
  }
  if (!answered) {
    std::cerr << "floodline: " << s.equilibrium.message << "\n";
    return kExitNoAnswer;
  }
  return kExitOk;
}

}  // namespace

void add_loadcase(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<LoadcaseOptions>();
  auto* cmd = app.add_subcommand("loadcase", "the intact condition of a load case: masses, tanks, GM");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("--loadcase", o->loadcase, "load case name")->required();
  add_json_flag(cmd, o->out);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
