// floodline command line (interfaces.md "Command line"). Exit status: 0 success, 2 bad input, 3 a
// computation that has no answer (no equilibrium, the ship sinks).
#include <fmt/format.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "floodline/engine/analysis.hpp"
#include "floodline/engine/ship.hpp"
#include "floodline/hull/error.hpp"

namespace {

using floodline::InputError;
using floodline::engine::kDegPerRad;
using json = nlohmann::ordered_json;
namespace hull = floodline::hull;
namespace engine = floodline::engine;

constexpr int kExitOk = 0, kExitBadInput = 2, kExitNoAnswer = 3;

// For human tables: a value that rounds to zero at the printed precision prints as 0, not -0.
double shown(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(v * scale) == 0.0 ? 0.0 : v;
}

struct OutputFlags {
  bool json = false, csv = false;
};

void print_warnings(const engine::Ship& ship) {
  for (const auto& w : ship.warnings) std::cerr << "warning: " << w << "\n";
}

json hydrostatics_json(const hull::Hydrostatics& h, std::optional<double> mct_with_kg) {
  json j;
  j["status"] = hull::to_string(h.status);
  j["draft_m"] = h.waterplane.draft_m;
  j["heel_deg"] = h.waterplane.heel_rad * kDegPerRad;
  j["trim_m"] = h.waterplane.trim_m;
  j["volume_m3"] = h.volume_m3;
  j["displacement_t"] = h.displacement_t;
  j["lcb_m"] = h.lcb_m;
  j["tcb_m"] = h.tcb_m;
  j["kb_m"] = h.kb_m;
  j["waterplane_area_m2"] = h.waterplane_area_m2;
  j["lcf_m"] = h.lcf_m;
  j["tcf_m"] = h.tcf_m;
  j["it_m4"] = h.it_m4;
  j["il_m4"] = h.il_m4;
  j["bmt_m"] = h.bmt_m;
  j["bml_m"] = h.bml_m;
  j["kmt_m"] = h.kmt_m;
  j["kml_m"] = h.kml_m;
  j["tpc_t_per_cm"] = h.tpc_t_per_cm;
  j["mct_tm_per_cm"] = mct_with_kg ? *mct_with_kg : h.mct_tm_per_cm;
  j["cb"] = h.cb;
  j["cp"] = h.cp;
  j["cm"] = h.cm;
  j["cwp"] = h.cwp;
  j["wetted_area_m2"] = h.wetted_area_m2;
  j["midship_area_m2"] = h.midship_area_m2;
  return j;
}

int run_hydrostatics(const std::string& ship_path, const std::optional<double>& draft,
                     const std::string& drafts, double heel_deg, double trim_m, std::optional<double> vcg,
                     const OutputFlags& out) {
  if (draft && !drafts.empty())
    throw InputError("--draft/--drafts", "both given", "give either one draft or a range");
  if (!draft && drafts.empty())
    throw InputError("--draft", "no draft given", "add --draft T or --drafts A:STEP:B");
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const std::vector<double> ts =
      draft ? std::vector<double>{*draft} : engine::parse_range(drafts, "--drafts");
  const auto table = engine::hydrostatic_table(ship, ts, heel_deg, trim_m);
  const double lpp = ship.hull.particulars().length_m;
  auto mct = [&](const hull::Hydrostatics& h) -> std::optional<double> {
    if (!vcg) return std::nullopt;
    return hull::mct_tm_per_cm(h, *vcg, lpp);
  };
  if (out.json) {
    json rows = json::array();
    for (const auto& h : table) rows.push_back(hydrostatics_json(h, mct(h)));
    json doc;
    doc["ship"] = ship.info.name;
    doc["hull"] = ship.hull_description;
    doc["hydrostatics"] = rows;
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  if (out.csv) {
    bool header = true;
    for (const auto& h : table) {
      const json j = hydrostatics_json(h, mct(h));
      if (header) {
        std::string line;
        for (auto it = j.begin(); it != j.end(); ++it) line += (line.empty() ? "" : ",") + it.key();
        std::cout << line << "\n";
        header = false;
      }
      std::string line;
      for (auto it = j.begin(); it != j.end(); ++it) {
        line += line.empty() ? "" : ",";
        line += it->is_string() ? it->get<std::string>() : fmt::format("{:.10g}", it->get<double>());
      }
      std::cout << line << "\n";
    }
    return kExitOk;
  }
  fmt::print("{} — {}\nheel {:.2f}°, trim {:.3f} m, ρ = {} t/m³{}\n\n", ship.info.name, ship.hull_description,
             heel_deg, trim_m, ship.environment.water_density_t_per_m3,
             vcg ? fmt::format(", MCT with KG = {} m", *vcg) : std::string(", MCT from BMl (no KG given)"));
  fmt::print(
      "{:>8} {:>11} {:>11} {:>8} {:>8} {:>10} {:>8} {:>8} {:>9} {:>8} {:>8} {:>10} {:>6} {:>6} {:>6} {:>6} "
      "{:>10} "
      "{}\n",
      "T m", "Δ t", "∇ m³", "LCB m", "KB m", "Awp m²", "LCF m", "BMt m", "BMl m", "KMt m", "TPC t/cm",
      "MCT t·m/cm", "Cb", "Cp", "Cm", "Cwp", "S m²", "status");
  for (const auto& h : table) {
    const double m = mct(h).value_or(h.mct_tm_per_cm);
    fmt::print(
        "{:8.3f} {:11.2f} {:11.2f} {:8.3f} {:8.3f} {:10.2f} {:8.3f} {:8.3f} {:9.3f} {:8.3f} {:8.3f} {:10.3f} "
        "{:6.4f} {:6.4f} {:6.4f} {:6.4f} {:10.2f} {}\n",
        h.waterplane.draft_m, h.displacement_t, h.volume_m3, h.lcb_m, h.kb_m, h.waterplane_area_m2, h.lcf_m,
        h.bmt_m, h.bml_m, h.kmt_m, h.tpc_t_per_cm, m, h.cb, h.cp, h.cm, h.cwp, h.wetted_area_m2,
        hull::to_string(h.status));
  }
  return kExitOk;
}

json equilibrium_json(const hull::Equilibrium& e) {
  json j;
  j["status"] = hull::to_string(e.status);
  if (!e.message.empty()) j["message"] = e.message;
  j["draft_m"] = e.waterplane.draft_m;
  j["draft_aft_m"] = e.draft_aft_m;
  j["draft_fwd_m"] = e.draft_fwd_m;
  j["heel_deg"] = e.attitude.heel_rad * kDegPerRad;
  j["trim_m"] = e.waterplane.trim_m;
  j["gm_m"] = e.gm_m;
  j["gml_m"] = e.gml_m;
  j["lcb_m"] = e.centre_of_buoyancy_m[0];
  j["tcb_m"] = e.centre_of_buoyancy_m[1];
  j["kb_m"] = e.centre_of_buoyancy_m[2];
  return j;
}

int run_gz(const std::string& ship_path, const std::string& loadcase, const std::string& heels,
           const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const engine::LoadCase& lc = ship.loadcase(loadcase);
  const std::vector<double> hs = engine::parse_range(heels, "--heel");
  const engine::IntactStability r = engine::intact_stability(ship, lc, hs);
  const bool answered = r.equilibrium.status == hull::EquilibriumStatus::converged &&
                        r.gz.status == hull::EquilibriumStatus::converged;
  if (out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["loadcase"] = lc.name;
    doc["equilibrium"] = equilibrium_json(r.equilibrium);
    json pts = json::array();
    for (const auto& p : r.gz.points) {
      json j;
      j["heel_deg"] = p.heel_rad * kDegPerRad;
      j["status"] = hull::to_string(p.status);
      j["gz_m"] = p.gz_m;
      j["draft_m"] = p.waterplane_defined ? json(p.waterplane.draft_m) : json(nullptr);
      j["trim_m"] = p.waterplane_defined ? json(p.waterplane.trim_m) : json(nullptr);
      pts.push_back(j);
    }
    doc["gz"] = pts;
    doc["gz_status"] = hull::to_string(r.gz.status);
    doc["gz_max_m"] = r.gz.gz_max_m;
    doc["heel_at_gz_max_deg"] = r.gz.heel_at_gz_max_rad * kDegPerRad;
    doc["range_deg"] = r.gz.range_rad * kDegPerRad;
    doc["vanishing_angle_deg"] =
        r.gz.vanishing_found ? json(r.gz.vanishing_angle_rad * kDegPerRad) : json(nullptr);
    std::cout << doc.dump(2) << "\n";
  } else if (out.csv) {
    std::cout << "heel_deg,gz_m,draft_m,trim_m,status\n";
    for (const auto& p : r.gz.points)
      std::cout << fmt::format("{:.10g},{:.10g},{},{},{}\n", p.heel_rad * kDegPerRad, p.gz_m,
                               p.waterplane_defined ? fmt::format("{:.10g}", p.waterplane.draft_m) : "",
                               p.waterplane_defined ? fmt::format("{:.10g}", p.waterplane.trim_m) : "",
                               hull::to_string(p.status));
  } else {
    const auto& e = r.equilibrium;
    fmt::print("{} — load case {}: Δ = {} t, G = ({}, {}, {}) m\n", ship.info.name, lc.name,
               lc.displacement_t, lc.lcg_m, lc.tcg_m, lc.vcg_m);
    fmt::print(
        "equilibrium: {}  draft {:.4f} m (aft {:.4f}, fwd {:.4f}), heel {:.3f}°, trim {:.4f} m, GM {:.4f} m, "
        "GMl {:.3f} m\n",
        hull::to_string(e.status), e.waterplane.draft_m, e.draft_aft_m, e.draft_fwd_m,
        shown(e.attitude.heel_rad * kDegPerRad, 3), shown(e.waterplane.trim_m, 4), e.gm_m, e.gml_m);
    if (!e.message.empty()) fmt::print("  {}\n", e.message);
    fmt::print("\n{:>10} {:>10} {:>10} {:>10}  {}\n", "heel °", "GZ m", "draft m", "trim m", "status");
    for (const auto& p : r.gz.points)
      fmt::print("{:10.2f} {:10.4f} {:>10} {:>10}  {}\n", shown(p.heel_rad * kDegPerRad, 2), shown(p.gz_m, 4),
                 p.waterplane_defined ? fmt::format("{:.4f}", shown(p.waterplane.draft_m, 4)) : "-",
                 p.waterplane_defined ? fmt::format("{:.4f}", shown(p.waterplane.trim_m, 4)) : "-",
                 hull::to_string(p.status));
    fmt::print("\nGZmax {:.4f} m at {:.1f}°, range {:.2f}° {}\n", r.gz.gz_max_m,
               r.gz.heel_at_gz_max_rad * kDegPerRad, r.gz.range_rad * kDegPerRad,
               r.gz.vanishing_found
                   ? fmt::format("(vanishing at {:.2f}°)", r.gz.vanishing_angle_rad * kDegPerRad)
                   : std::string("(GZ positive to the last heel computed)"));
  }
  if (!answered) {
    std::cerr << "floodline: " << (r.equilibrium.message.empty() ? r.gz.message : r.equilibrium.message)
              << "\n";
    return kExitNoAnswer;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"floodline — exact hydrostatics and probabilistic damage stability (SOLAS II-1 B-1)"};
  app.require_subcommand(1);
  OutputFlags out;
  std::string ship_path;

  auto* hydro = app.add_subcommand("hydrostatics", "hydrostatics at a waterplane (draft, heel, trim)");
  std::optional<double> draft, vcg;
  std::string drafts;
  double heel_deg = 0.0, trim_m = 0.0;
  hydro->add_option("ship", ship_path, "ship file (YAML)")->required();
  hydro->add_option("--draft", draft, "draft amidships, m");
  hydro->add_option("--drafts", drafts, "range of drafts A:STEP:B, m");
  hydro->add_option("--heel", heel_deg, "heel, degrees (positive starboard down)");
  hydro->add_option("--trim", trim_m, "trim, m (positive by the stern)");
  hydro->add_option("--vcg", vcg, "KG, m: MCT from GMl instead of BMl");
  hydro->add_flag("--json", out.json, "one JSON document on stdout");
  hydro->add_flag("--csv", out.csv, "CSV on stdout");

  auto* gz = app.add_subcommand("gz", "equilibrium and GZ curve (free trim, constant displacement)");
  std::string loadcase, heels = "0:5:60";
  gz->add_option("ship", ship_path, "ship file (YAML)")->required();
  gz->add_option("--loadcase", loadcase, "load case name")->required();
  gz->add_option("--heel", heels, "heels A:STEP:B, degrees")->capture_default_str();
  gz->add_flag("--json", out.json, "one JSON document on stdout");
  gz->add_flag("--csv", out.csv, "CSV on stdout");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  try {
    if (out.json && out.csv) throw InputError("--json/--csv", "both given", "choose one output format");
    if (hydro->parsed()) return run_hydrostatics(ship_path, draft, drafts, heel_deg, trim_m, vcg, out);
    if (gz->parsed()) return run_gz(ship_path, loadcase, heels, out);
  } catch (const InputError& e) {
    std::cerr << "floodline: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "floodline: internal error: " << e.what() << "\n";
    return 1;
  }
  return kExitOk;
}
