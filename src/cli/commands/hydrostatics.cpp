// floodline hydrostatics SHIP (--draft T | --drafts A:STEP:B) [--heel DEG] [--trim M] [--vcg KG]
#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <optional>

#include "../common.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/io/text.hpp"

namespace floodline::cli {
namespace {

struct HydrostaticsOptions {
  std::string ship;
  std::optional<double> draft, vcg;
  std::string drafts;
  double heel_deg = 0.0, trim_m = 0.0;
  OutputFlags out;
};

int run(const HydrostaticsOptions& o) {
  if (o.draft && !o.drafts.empty())
    throw InputError("--draft/--drafts", "both given", "give either one draft or a range");
  if (!o.draft && o.drafts.empty())
    throw InputError("--draft", "no draft given", "add --draft T or --drafts A:STEP:B");
  const engine::Ship ship = load_ship(o.ship);
  const std::vector<double> ts =
      o.draft ? std::vector<double>{*o.draft} : io::parse_range(o.drafts, "--drafts");
  const auto table = engine::hydrostatic_table(ship, ts, o.heel_deg, o.trim_m);
  const double lpp = ship.hull.particulars().length_m;
  std::vector<std::optional<double>> mct;
  for (const auto& h : table)
    mct.push_back(o.vcg ? std::optional<double>(hull::mct_tm_per_cm(h, *o.vcg, lpp)) : std::nullopt);
  if (o.out.json) {
    json rows = json::array();
    for (std::size_t k = 0; k < table.size(); ++k) rows.push_back(io::to_json(table[k], mct[k]));
    json doc;
    doc["ship"] = ship.info.name;
    doc["hull"] = ship.hull_description;
    doc["hydrostatics"] = rows;
    io::add_ship_notes(doc, ship);
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  if (o.out.csv) {
    std::cout << io::hydrostatics_csv(table, mct);
    return kExitOk;
  }
  fmt::print(
      "{} — {}\nheel {:.2f}°, trim {:.3f} m, ρ = {} t/m³{}\n", ship.info.name, ship.hull_description,
      o.heel_deg, o.trim_m, ship.environment.water_density_t_per_m3,
      o.vcg ? fmt::format(", MCT with KG = {} m", *o.vcg) : std::string(", MCT from BMl (no KG given)"));
  const bool on_lpp = ship.hull.particulars().length_is_lpp;
  fmt::print("form coefficients on {} and the waterline breadth Bwl at each draft, T at x = {} m\n\n",
             on_lpp ? fmt::format("Lpp = {} m", lpp) : std::string("Lwl (no Lpp given: hull.lpp_m)"),
             ship.hull.particulars().x_reference_m);
  fmt::print(
      "{:>8} {:>11} {:>11} {:>8} {:>8} {:>10} {:>8} {:>8} {:>9} {:>8} {:>8} {:>10} {:>8} {:>7} {:>6} {:>6} "
      "{:>6} {:>6} {:>10} {}\n",
      "T m", "Δ t", "∇ m³", "LCB m", "KB m", "Awp m²", "LCF m", "BMt m", "BMl m", "KMt m", "TPC t/cm",
      "MCT t·m/cm", "Lwl m", "Bwl m", "Cb", "Cp", "Cm", "Cwp", "S m²", "status");
  for (std::size_t k = 0; k < table.size(); ++k) {
    const auto& h = table[k];
    const double m = mct[k].value_or(h.mct_tm_per_cm);
    fmt::print(
        "{:8.3f} {:11.2f} {:11.2f} {:8.3f} {:8.3f} {:10.2f} {:8.3f} {:8.3f} {:9.3f} {:8.3f} {:8.3f} {:10.3f} "
        "{:8.3f} {:7.3f} {:6.4f} {:6.4f} {:6.4f} {:6.4f} {:10.2f} {}\n",
        h.waterplane.draft_m, h.displacement_t, h.volume_m3, h.lcb_m, h.kb_m, h.waterplane_area_m2, h.lcf_m,
        h.bmt_m, h.bml_m, h.kmt_m, h.tpc_t_per_cm, m, h.lwl_m, h.bwl_m, h.cb, h.cp, h.cm, h.cwp,
        h.wetted_area_m2, hull::to_string(h.status));
  }
  return kExitOk;
}

}  // namespace

void add_hydrostatics(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<HydrostaticsOptions>();
  auto* cmd = app.add_subcommand("hydrostatics", "hydrostatics at a waterplane (draft, heel, trim)");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("--draft", o->draft, "draft amidships, m");
  cmd->add_option("--drafts", o->drafts, "range of drafts A:STEP:B, m");
  cmd->add_option("--heel", o->heel_deg, "heel, degrees (positive starboard down)");
  cmd->add_option("--trim", o->trim_m, "trim, m (positive by the stern)");
  cmd->add_option("--vcg", o->vcg, "KG, m: MCT from GMl instead of BMl");
  add_json_flag(cmd, o->out);
  add_csv_flag(cmd, o->out);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
