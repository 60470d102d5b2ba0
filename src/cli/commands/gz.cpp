// floodline gz SHIP --loadcase LC [--damage D] [--heel A:STEP:B]: equilibrium and GZ, intact or damaged.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/io/text.hpp"
#include "print_damage.hpp"

namespace floodline::cli {
namespace {

const char* side_name(int side) {
  return side < 0 ? "port" : "starboard";
}

struct GzOptions {
  std::string ship, loadcase, heels = "0:5:60", damage;
  FloodingFlags flooding;
  OutputFlags out;
};

int run_damaged(const engine::Ship& ship, const engine::LoadCase& lc, const GzOptions& o,
                const std::vector<double>& hs, compartments::FloodingOptions fo) {
  // Damaged: the curve starts at θe and runs in the direction of the heel; --heel gives 0:STEP:EXTENT.
  if (hs.size() < 2 || hs.front() != 0.0)
    throw InputError("--heel " + o.heels, "with --damage the heels are measured from the damaged equilibrium",
                     "give 0:STEP:EXTENT, e.g. 0:1:60");
  fo.gz_step_deg = hs[1] - hs[0];
  fo.gz_extent_deg = hs.back();
  const auto r = engine::damage_stability(ship, lc, ship.damage_case(o.damage), fo);
  if (o.out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["loadcase"] = lc.name;
    doc["damage"] = io::to_json(r);
    json eq;
    eq["status"] = compartments::to_string(r.status);
    const bool plane = r.equilibrium.waterplane_defined;  // on end: no draft or trim
    eq["draft_m"] = plane ? json(r.equilibrium.waterplane.draft_m) : json(nullptr);
    eq["heel_deg"] = r.equilibrium.attitude.heel_rad * kDegPerRad;
    eq["trim_m"] = plane ? json(r.equilibrium.waterplane.trim_m) : json(nullptr);
    eq["gm_m"] = r.equilibrium.gm_m;
    doc["equilibrium"] = eq;
    doc["gz"] = io::gz_points_json(r.gz, r.heel_direction);
    doc["gz_max_m"] = r.gz_max_m;
    doc["heel_at_gz_max_deg"] = r.heel_at_gz_max_rad * kDegPerRad;
    doc["range_deg"] = r.range_rad * kDegPerRad;
    io::add_ship_notes(doc, ship);
    std::cout << doc.dump(2) << "\n";
  } else if (o.out.csv) {
    std::cout << io::gz_points_csv(r.gz, r.heel_direction);
  } else {
    fmt::print("{} — load case {}\n", ship.info.name, lc.name);
    print_damage(r);
    // A capsize at an unstable balance floats but has no curve: no empty table under its figures.
    if (compartments::has_gz_figures(r.status)) print_gz_table(r.gz, r.heel_direction);
  }
  if (!compartments::has_floating_position(r)) {
    std::cerr << "floodline: " << r.message << "\n";
    return kExitNoAnswer;
  }
  return kExitOk;
}

int run(const GzOptions& o) {
  const compartments::FloodingOptions fo = flooding_options(o.flooding);
  const engine::Ship ship = load_ship(o.ship);
  const engine::LoadCase& lc = ship.loadcase(o.loadcase);
  const std::vector<double> hs = io::parse_range(o.heels, "--heel");
  if (!o.damage.empty()) return run_damaged(ship, lc, o, hs, fo);
  const engine::IntactStability r = engine::intact_stability(ship, lc, hs);
  const bool answered = r.equilibrium.status == hull::EquilibriumStatus::converged &&
                        r.gz.status == hull::EquilibriumStatus::converged;
  if (o.out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["loadcase"] = lc.name;
    doc["equilibrium"] = io::to_json(r.equilibrium);
    doc["gz"] = io::gz_points_json(r.gz.points, 1.0);
    doc["gz_status"] = hull::to_string(r.gz.status);
    // The top-level summary is of the first side asked for (starboard when the heels reach it); every side
    // asked for is under "summaries".
    const hull::GzSummary first = r.sides.empty() ? hull::GzSummary{} : r.sides.front();
    doc["summary_side"] = side_name(first.side);
    doc["gz_max_m"] = first.gz_max_m;
    doc["heel_at_gz_max_deg"] = first.heel_at_gz_max_rad * kDegPerRad;
    doc["range_deg"] = first.range_rad * kDegPerRad;
    doc["vanishing_angle_deg"] =
        first.vanishing_found ? json(first.vanishing_angle_rad * kDegPerRad) : json(nullptr);
    json sums = json::array();
    for (const auto& s : r.sides)
      sums.push_back({{"side", side_name(s.side)},
                      {"gz_max_m", s.gz_max_m},
                      {"heel_at_gz_max_deg", s.heel_at_gz_max_rad * kDegPerRad},
                      {"range_deg", s.range_rad * kDegPerRad},
                      {"vanishing_angle_deg",
                       s.vanishing_found ? json(s.vanishing_angle_rad * kDegPerRad) : json(nullptr)}});
    doc["summaries"] = sums;
    io::add_ship_notes(doc, ship);
    std::cout << doc.dump(2) << "\n";
  } else if (o.out.csv) {
    std::cout << io::gz_points_csv(r.gz.points, 1.0);
  } else {
    const auto& e = r.equilibrium;
    fmt::print("{} — load case {}: Δ = {:.2f} t, G = ({:.3f}, {:.3f}, {:.3f}) m\n", ship.info.name, lc.name,
               e.displacement_t, e.centre_of_gravity_m[0], shown(e.centre_of_gravity_m[1], 3),
               e.centre_of_gravity_m[2]);
    fmt::print(
        "equilibrium: {}  draft {:.4f} m (aft {:.4f}, fwd {:.4f}), heel {:.3f}°, trim {:.4f} m, GM {:.4f} m "
        "(solid {:.4f}), GMl {:.3f} m\n",
        hull::to_string(e.status), e.waterplane.draft_m, e.draft_aft_m, e.draft_fwd_m,
        shown(e.attitude.heel_rad * kDegPerRad, 3), shown(e.waterplane.trim_m, 4), e.gm_m, e.gm_solid_m,
        e.gml_m);
    if (!e.message.empty()) fmt::print("  {}\n", e.message);
    print_gz_table(r.gz.points, 1.0);
    fmt::print("\n");
    for (const auto& s : r.sides) {
      // A range that reaches the last heel computed is cut there: "≥".
      const char* cut = s.vanishing_found ? "" : "≥ ";
      const bool max_at_end = !s.vanishing_found && s.heel_at_gz_max_rad == s.vanishing_angle_rad;
      fmt::print("to {}: GZmax {}{:.4f} m at {:.1f}°, range {}{:.2f}° {}\n", side_name(s.side),
                 max_at_end ? "≥ " : "", s.gz_max_m, shown(s.heel_at_gz_max_rad * kDegPerRad, 1), cut,
                 s.range_rad * kDegPerRad,
                 s.vanishing_found ? fmt::format("(vanishing at {:.2f}°)", s.vanishing_angle_rad * kDegPerRad)
                                   : std::string("(righting to the last heel computed)"));
    }
  }
  if (!answered) {
    std::cerr << "floodline: " << (r.equilibrium.message.empty() ? r.gz.message : r.equilibrium.message)
              << "\n";
    return kExitNoAnswer;
  }
  return kExitOk;
}

}  // namespace

void add_gz(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<GzOptions>();
  auto* cmd = app.add_subcommand("gz", "equilibrium and GZ curve (free trim, constant displacement)");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("--loadcase", o->loadcase, "load case name")->required();
  cmd->add_option("--heel", o->heels, "heels A:STEP:B, degrees (with --damage: from θe, 0:STEP:EXTENT)")
      ->capture_default_str();
  cmd->add_option("--damage", o->damage, "damage case: GZ of the flooded ship from its equilibrium");
  add_flooding_flags(cmd, o->flooding);
  add_json_flag(cmd, o->out);
  add_csv_flag(cmd, o->out);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
