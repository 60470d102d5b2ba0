// floodline flood SHIP --loadcase LC --case D: a damage case flooded in time through the flood openings.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"

namespace floodline::cli {
namespace {

struct FloodOptions {
  std::string ship, loadcase, case_name, draught = "ds";
  compartments::ProgressiveFloodingOptions flooding;
  double breach_area_m2 = 0.0;
  OutputFlags out;
};

std::string list(const std::vector<std::string>& v) {
  std::string t;
  for (const auto& x : v) t += (t.empty() ? "" : ", ") + x;
  return t.empty() ? std::string("none") : t;
}

int run(FloodOptions o) {
  o.flooding.flooding.draught = parse_draught(o.draught);
  const engine::Ship ship = load_ship(o.ship);
  const engine::LoadCase& lc = ship.loadcase(o.loadcase);
  const compartments::DamageCase& dc = ship.damage_case(o.case_name);
  if (!(o.breach_area_m2 >= 0.0))
    throw InputError("--breach-area", "must not be negative", "0 floods the breached rooms at once");
  compartments::Breach breach;
  breach.area_m2 = o.breach_area_m2;
  const engine::FloodStudy study = engine::flood_study(ship, lc, dc, o.flooding, breach);
  const compartments::ProgressiveFlooding& run = study.run;
  const regulations::IntermediateAssessment& a = study.assessment;
  const auto& net = run.network;
  if (o.out.json) {
    json doc = io::flood_json(ship, lc.name, dc, run, a, o.flooding.dt_s);
    io::add_ship_notes(doc, ship);
    std::cout << doc.dump(2) << "\n";
  } else if (o.out.csv) {
    std::cout << io::flood_csv(ship, run);
  } else {
    std::vector<std::string> rooms, open;
    for (std::size_t i : net.rooms) rooms.push_back(ship.compartments[i].name);
    for (std::size_t i : net.open_to_sea) open.push_back(ship.compartments[i].name);
    fmt::print("{} — load case {}, damage {}: {} after {:.1f} s ({})\n", ship.info.name, lc.name, dc.name,
               compartments::to_string(run.status), run.end_time_s, run.message);
    fmt::print("  open to the sea at once: {}; rooms flooding in time: {}\n", list(open), list(rooms));
    for (const auto& op : net.openings) {
      const auto sides = io::opening_sides(ship, run, op);
      fmt::print("  opening {:<16} {:<14} {} → {}, {:.3f} m², Cd {:.3f}\n", op.name,
                 compartments::to_string(op.kind), sides.first, sides.second, op.area_m2,
                 op.discharge_coefficient);
    }
    for (const auto& e : run.history.events)
      fmt::print("  t = {:.1f} s: {} {}\n", e.time_s, e.opening, e.what);
    if (run.has_cross_flooding)
      fmt::print("  cross-flooding equalised {}\n",
                 run.equalisation_time_s ? fmt::format("at t = {:.1f} s", *run.equalisation_time_s)
                                         : std::string("not within the run"));
    fmt::print("\n{:<34} {:>8} {:>10} {:>9} {:>8} {:>8} {:>8} {:>8} {:>7} {:>6}\n", "stage", "t s", "water t",
               "draft m", "heel °", "trim m", "GM m", "GZmax m", "range °", "s_int");
    for (std::size_t k = 0; k < run.stages.size(); ++k) {
      const auto& st = run.stages[k];
      const auto& r = st.result;
      const double s_int = study.stage_s_intermediate[k];
      if (!compartments::has_floating_position(r)) {
        fmt::print("{:<34} {:8.1f} {:10.1f} {:>9}\n", st.label, st.time_s, r.flood_water_t,
                   compartments::to_string(r.status));
        continue;
      }
      // As in `damage`: a stage that capsizes at an unstable balance has no GZmax or range, and one standing
      // on end no draft or trim ("-", not placeholders).
      const bool plane = r.equilibrium.waterplane_defined, gz = compartments::has_gz_figures(r.status);
      fmt::print("{:<34} {:8.1f} {:10.1f} {:>9} {:8.3f} {:>8} {:8.4f} {:>8} {:>7} {:>6}\n", st.label,
                 st.time_s, r.flood_water_t,
                 plane ? fmt::format("{:.4f}", r.equilibrium.waterplane.draft_m) : "-",
                 shown(r.equilibrium.attitude.heel_rad * kDegPerRad, 3),
                 plane ? fmt::format("{:.4f}", shown(r.equilibrium.waterplane.trim_m, 4)) : "-",
                 r.equilibrium.gm_m, gz ? fmt::format("{:.4f}", r.gz_max_m) : "-",
                 gz ? fmt::format("{:.2f}", r.range_rad * kDegPerRad) : "-",
                 std::isnan(s_int) ? std::string() : fmt::format("{:.4f}", s_int));
    }
    if (ship.subdivision && !ship.subdivision->data.immersion_limits.empty()) {
      std::string under;
      for (std::size_t k = 0; k < run.stages.size(); ++k) {
        const std::vector<std::string> names = engine::immersion_limits_under(ship, run, k);
        if (!names.empty()) under += fmt::format("\n  {}: {}", run.stages[k].label, list(names));
      }
      fmt::print(
          "\nimmersion limits under the waterline (SOLAS II-1/7-2.5.3 at every stage, 7-2.5.2.2 at the "
          "final one):{}\n",
          under.empty() ? " none" : under);
    }
    for (const auto& st : run.stages)
      if (const auto note = io::deck_immersed_note(st.result)) fmt::print("\n{}: {}\n", st.label, *note);
    fmt::print("\ns_intermediate (SOLAS II-1/7-2.2, {} ship) = {:.4f}{}\n",
               ship.info.type == engine::ShipType::passenger ? "passenger" : "cargo", a.s_intermediate,
               a.reason.empty() ? "" : " — " + a.reason);
    fmt::print("(the time history of levels, flows and floating position: --csv or --json)\n");
  }
  if (run.status == compartments::ProgressiveStatus::sinks ||
      run.status == compartments::ProgressiveStatus::capsizes ||
      run.status == compartments::ProgressiveStatus::not_converged) {
    std::cerr << "floodline: damage " << dc.name << ": " << compartments::to_string(run.status) << ": "
              << run.message << "\n";
    return kExitNoAnswer;
  }
  return kExitOk;
}

}  // namespace

void add_flood(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<FloodOptions>();
  auto* cmd = app.add_subcommand(
      "flood",
      "a damage case flooded in time through the flood openings: levels, flows, floating position, stages");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("--loadcase", o->loadcase, "load case name")->required();
  cmd->add_option("--case", o->case_name, "damage case name")->required();
  cmd->add_option("--time", o->flooding.duration_s,
                  "duration, s (the run stops earlier once the flows die out)")
      ->capture_default_str();
  cmd->add_option("--dt", o->flooding.dt_s, "time step, s (backward Euler)")->capture_default_str();
  cmd->add_option(
         "--breach-area", o->breach_area_m2,
         "m² per breached room: flood through a hole in the shell (0: at once, the SOLAS assumption)")
      ->capture_default_str();
  cmd->add_option("--draught", o->draught, "ds, dp or dl: which SOLAS permeabilities")->capture_default_str();
  cmd->add_option("--record-every", o->flooding.record_every, "keep every n-th step in the history")
      ->capture_default_str();
  cmd->add_flag("--air", o->flooding.air_compressibility,
                "trapped air: compartments with air_vented: false resist the inflow (Boyle)");
  add_json_flag(cmd, o->out);
  add_csv_flag(cmd, o->out, "the time history as CSV on stdout");
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
