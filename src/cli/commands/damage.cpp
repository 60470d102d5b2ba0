// floodline damage SHIP --loadcase LC (--case D | --all): the flooded equilibrium of damage cases.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/io/json.hpp"

namespace floodline::cli {
namespace {

struct DamageOptions {
  std::string ship, loadcase, case_name;
  bool all = false;
  FloodingFlags flooding;
  OutputFlags out;
};

int run(const DamageOptions& o) {
  const compartments::FloodingOptions fo = flooding_options(o.flooding);
  if (o.all == !o.case_name.empty())
    throw InputError("--case/--all", "give exactly one", "--case D or --all");
  const engine::Ship ship = load_ship(o.ship);
  const engine::LoadCase& lc = ship.loadcase(o.loadcase);
  std::vector<const compartments::DamageCase*> cases;
  if (o.all) {
    if (ship.damage_cases.empty())
      throw InputError(o.ship, "--all: the ship file lists no damage cases",
                       "add them under `damage_cases:`");
    for (const auto& d : ship.damage_cases) cases.push_back(&d);
  } else {
    cases.push_back(&ship.damage_case(o.case_name));
  }
  std::vector<compartments::DamageResult> results;
  for (const auto* d : cases) results.push_back(engine::damage_stability(ship, lc, *d, fo));
  if (o.out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["loadcase"] = lc.name;
    json arr = json::array();
    for (const auto& r : results) arr.push_back(io::to_json(r));
    doc["cases"] = arr;
    io::add_ship_notes(doc, ship);
    std::cout << doc.dump(2) << "\n";
  } else if (o.out.csv) {
    std::cout << io::damage_csv(results);
  } else {
    fmt::print("{} — load case {}\n\n", ship.info.name, lc.name);
    fmt::print("{:<10} {:<22} {:>22} {:>9} {:>8} {:>8} {:>8} {:>8} {:>7} {:>7}\n", "case", "compartments",
               "status", "draft m", "heel °", "trim m", "GM m", "GZmax m", "θv °", "range °");
    for (const auto& r : results) {
      std::string names;
      for (const auto& c : r.compartments) names += (names.empty() ? "" : ",") + c;
      if (!compartments::has_floating_position(r)) {
        fmt::print("{:<10} {:<22} {:>22}\n", r.name, names, compartments::to_string(r.status));
        continue;
      }
      // A capsize at a converged (unstable) heel has a position but no GZmax, θv or range: "-"; standing on
      // end it has no draft or trim either.
      const bool gz = compartments::has_gz_figures(r.status);
      const bool plane = r.equilibrium.waterplane_defined;
      fmt::print("{:<10} {:<22} {:>22} {:>9} {:8.3f} {:>8} {:8.4f} {:>8} {:>7} {:>7}\n", r.name, names,
                 compartments::to_string(r.status),
                 plane ? fmt::format("{:.4f}", r.equilibrium.waterplane.draft_m) : "-",
                 shown(r.equilibrium.attitude.heel_rad * kDegPerRad, 3),
                 plane ? fmt::format("{:.4f}", shown(r.equilibrium.waterplane.trim_m, 4)) : "-",
                 r.equilibrium.gm_m, gz ? fmt::format("{:.4f}", r.gz_max_m) : "-",
                 gz ? fmt::format("{:.2f}", r.theta_v_rad * kDegPerRad) : "-",
                 gz ? fmt::format("{:.2f}", r.range_rad * kDegPerRad) : "-");
    }
    for (const auto& r : results)
      if (const auto note = io::deck_immersed_note(r)) fmt::print("\n{}: {}\n", r.name, *note);
  }
  for (const auto& r : results)
    if (!compartments::has_floating_position(r)) {
      std::cerr << "floodline: damage " << r.name << ": " << r.message << "\n";
      return kExitNoAnswer;
    }
  return kExitOk;
}

}  // namespace

void add_damage(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<DamageOptions>();
  auto* cmd = app.add_subcommand("damage", "flooded equilibrium and GZ per damage case");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("--loadcase", o->loadcase, "load case name")->required();
  cmd->add_option("--case", o->case_name, "damage case name");
  cmd->add_flag("--all", o->all, "every damage case of the ship file");
  add_flooding_flags(cmd, o->flooding);
  add_json_flag(cmd, o->out);
  add_csv_flag(cmd, o->out);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
