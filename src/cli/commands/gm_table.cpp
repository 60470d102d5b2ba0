// floodline gm-table SHIP [--gm WHICH]: GM of every load case intact and after every damage case.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/io/gm_table.hpp"

namespace floodline::cli {
namespace {

struct GmTableOptions {
  std::string ship, which = "lost_buoyancy";
  OutputFlags out;
};

int run(const GmTableOptions& o) {
  const engine::Ship ship = load_ship(o.ship);
  if (ship.damage_cases.empty())
    throw InputError(o.ship, "the ship file lists no damage cases", "add damage_cases");
  const dynamics::GmTable t =
      engine::damage_gm_table(ship, engine::parse_damaged_gm(o.which, "--gm " + o.which));
  if (o.out.csv) {
    std::cout << io::gm_table_csv(t);
    return kExitOk;
  }
  if (o.out.json) {
    json j;
    j["ship"] = ship.info.name;
    j["damaged_gm"] = o.which;
    j["loadcases"] = t.loadcases;
    j["intact_gm_m"] = t.intact_gm_m;
    json rows = json::array();
    for (const auto& r : t.rows) {
      json gm = json::array();
      for (double g : r.gm_m) gm.push_back(std::isfinite(g) ? json(g) : json(nullptr));
      rows.push_back({{"case", r.damage_case}, {"compartments", r.compartment}, {"gm_m", gm}});
    }
    j["rows"] = rows;
    io::add_ship_notes(j, ship);
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  fmt::print("{}: GM (m) intact and after each damage case ({})\n{:<8}{:<10}", ship.info.name, o.which,
             "case", "tanks");
  for (const auto& l : t.loadcases) fmt::print("{:>9}", l);
  fmt::print("\n{:<18}", "Intact");
  for (double g : t.intact_gm_m) fmt::print("{:>9.3f}", g);
  fmt::print("\n");
  for (const auto& r : t.rows) {
    fmt::print("{:<8}{:<10}", r.damage_case, r.compartment);
    for (double g : r.gm_m) fmt::print("{:>9}", std::isfinite(g) ? fmt::format("{:.3f}", g) : "sinks");
    fmt::print("\n");
  }
  return kExitOk;
}

}  // namespace

void add_gm_table(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<GmTableOptions>();
  auto* cmd = app.add_subcommand("gm-table", "GM of every load case intact and after every damage case");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("--gm", o->which, "which damaged GM: lost_buoyancy, intact_displacement, added_weight")
      ->capture_default_str();
  add_json_flag(cmd, o->out);
  add_csv_flag(cmd, o->out, "CSV shaped like the study's Table 5 on stdout");
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
