// floodline cases SHIP: the damage cases SOLAS II-1/7-1 generates from the zones, with p and r.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/engine/analysis.hpp"

namespace floodline::cli {
namespace {

struct CasesOptions {
  std::string ship;
  OutputFlags out;
};

int run(const CasesOptions& o) {
  const engine::Ship ship = load_ship(o.ship);
  std::vector<std::string> warnings;
  const auto cases = engine::generated_cases(ship, &warnings);
  for (const auto& w : warnings) std::cerr << "warning: " << w << "\n";
  double sum = 0;
  for (const auto& g : cases) sum += g.p;
  if (o.out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    json arr = json::array();
    for (const auto& g : cases) arr.push_back(io::case_json(ship, g));
    doc["cases"] = arr;
    doc["sum_p"] = sum;
    io::add_ship_notes(doc, ship, warnings);
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  fmt::print("{} — {} damage cases (SOLAS II-1/7-1), Σp = {:.12f}\n\n", ship.info.name, cases.size(), sum);
  fmt::print("{:>7} {:>10} {:>8} {:>8} {:>12} {:>10}  {}\n", "zones", "side", "barrier", "b m", "p", "r",
             "compartments");
  for (const auto& g : cases)
    fmt::print("{:>7} {:>10} {:>8} {:8.3f} {:12.8f} {:10.6f}  {}\n", io::zone_text(g),
               regulations::to_string(g.side), g.barrier, g.b_m, g.p, g.r,
               io::names_text(ship, g.compartments));
  return kExitOk;
}

}  // namespace

void add_cases(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<CasesOptions>();
  auto* cmd =
      app.add_subcommand("cases", "the damage cases SOLAS II-1/7-1 generates from the zones, with p and r");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  add_json_flag(cmd, o->out);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
