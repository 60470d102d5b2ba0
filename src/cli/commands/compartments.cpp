// floodline compartments SHIP [--json|--csv]: every compartment and tank as the engine carved it.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/engine/inventory.hpp"

namespace floodline::cli {
namespace {

struct CompartmentsOptions {
  std::string ship;
  OutputFlags out;
};

std::string zones_text(const engine::CompartmentInfo& c) {
  if (!c.placement) return "-";
  return c.placement->first_zone == c.placement->last_zone
             ? std::to_string(c.placement->first_zone)
             : std::to_string(c.placement->first_zone) + "-" + std::to_string(c.placement->last_zone);
}

std::string fills_text(const engine::CompartmentInfo& c) {
  std::string s;
  for (const auto& f : c.fills)
    s += fmt::format("{}{} {:.1f} %", s.empty() ? "" : ", ", f.loadcase, 100.0 * f.fill);
  return s.empty() ? "-" : s;
}

int run(const CompartmentsOptions& o) {
  const engine::Ship ship = load_ship(o.ship);
  const auto inv = engine::compartment_inventory(ship);
  if (o.out.json) {
    json arr = json::array();
    for (const auto& i : inv) {
      const auto& c = ship.compartments[i.index];
      json fills = json::array();
      for (const auto& f : i.fills)
        fills.push_back({{"loadcase", f.loadcase}, {"fill", f.fill}, {"volume_m3", f.volume_m3}});
      arr.push_back(
          {{"name", c.name},
           {"type", compartments::to_string(c.type)},
           {"zones", i.placement ? json({i.placement->first_zone, i.placement->last_zone}) : json(nullptr)},
           {"side", i.placement ? json(compartments::to_string(i.placement->side)) : json(nullptr)},
           {"permeability",
            {{"ds", c.permeability.ds}, {"dp", c.permeability.dp}, {"dl", c.permeability.dl}}},
           {"volume_m3", c.volume_m3},
           {"flood_volume_m3",
            {{"ds", c.permeability.ds * c.volume_m3},
             {"dp", c.permeability.dp * c.volume_m3},
             {"dl", c.permeability.dl * c.volume_m3}}},
           {"centroid_m", {i.centroid_m[0], i.centroid_m[1], i.centroid_m[2]}},
           {"bounds_m",
            {{"x", {c.bounds.x_m[0], c.bounds.x_m[1]}},
             {"y", {c.bounds.y_m[0], c.bounds.y_m[1]}},
             {"z", {c.bounds.z_m[0], c.bounds.z_m[1]}}}},
           {"tank", !i.fills.empty()},
           {"fills", fills}});
    }
    json doc;
    doc["ship"] = ship.info.name;
    doc["compartments"] = arr;
    io::add_ship_notes(doc, ship);
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  if (o.out.csv) {
    std::cout
        << "name,type,zones,side,mu_ds,mu_dp,mu_dl,volume_m3,centroid_x_m,centroid_y_m,centroid_z_m,fills\n";
    for (const auto& i : inv) {
      const auto& c = ship.compartments[i.index];
      std::string fills;
      for (const auto& f : i.fills)
        fills += fmt::format("{}{}={:.10g}", fills.empty() ? "" : ";", f.loadcase, f.fill);
      std::cout << fmt::format("{},{},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{}\n",
                               c.name, compartments::to_string(c.type), zones_text(i),
                               i.placement ? compartments::to_string(i.placement->side) : "",
                               c.permeability.ds, c.permeability.dp, c.permeability.dl, c.volume_m3,
                               i.centroid_m[0], i.centroid_m[1], i.centroid_m[2], fills);
    }
    return kExitOk;
  }
  fmt::print("{} — {} compartments\n", ship.info.name, inv.size());
  fmt::print(
      "(volume: moulded, hull ∩ compartment; μ: SOLAS II-1/7-3 permeability at ds/dp/dl; zones and side at "
      "the ds draught; fill: of the moulded volume)\n\n");
  fmt::print("{:<12} {:<14} {:>6} {:>10} {:>16} {:>11} {:>26}  {}\n", "name", "type", "zones", "side",
             "μ ds/dp/dl", "volume m³", "centroid x, y, z m", "tank fills");
  double total = 0.0;
  for (const auto& i : inv) {
    const auto& c = ship.compartments[i.index];
    total += c.volume_m3;
    fmt::print(
        "{:<12} {:<14} {:>6} {:>10} {:>16} {:11.2f} {:>26}  {}\n", c.name, compartments::to_string(c.type),
        zones_text(i), i.placement ? compartments::to_string(i.placement->side) : "-",
        fmt::format("{:.2f}/{:.2f}/{:.2f}", c.permeability.ds, c.permeability.dp, c.permeability.dl),
        c.volume_m3,
        fmt::format("{:.3f}, {:.3f}, {:.3f}", i.centroid_m[0], shown(i.centroid_m[1], 3), i.centroid_m[2]),
        fills_text(i));
  }
  fmt::print("\ntotal {:.2f} m³ of the hull's {:.2f} m³\n", total, ship.hull.total_volume_m3());
  return kExitOk;
}

}  // namespace

void add_compartments(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<CompartmentsOptions>();
  auto* cmd = app.add_subcommand(
      "compartments",
      "every compartment and tank: type, zones, side, permeabilities, volume, centroid, fills");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  add_json_flag(cmd, o->out);
  add_csv_flag(cmd, o->out);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
