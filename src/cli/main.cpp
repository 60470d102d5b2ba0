// floodline command line (interfaces.md "Command line"). Exit status: 0 success, 2 bad input, 3 a
// computation that has no answer (no equilibrium, the ship sinks).
#include <fmt/format.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <thread>

#include "floodline/engine/analysis.hpp"
#include "floodline/engine/calibration.hpp"
#include "floodline/engine/dynamics/floquet.hpp"
#include "floodline/engine/dynamics/gm_table.hpp"
#include "floodline/engine/dynamics/nonlinear.hpp"
#include "floodline/engine/dynamics/ship_roll.hpp"
#include "floodline/engine/report.hpp"
#include "floodline/engine/ship.hpp"
#include "floodline/hull/error.hpp"
#include "floodline/regulations/intermediate.hpp"

namespace {

using floodline::InputError;
using floodline::engine::kDegPerRad;
using json = nlohmann::ordered_json;
namespace hull = floodline::hull;
namespace engine = floodline::engine;
namespace compartments = floodline::compartments;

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

json gz_points_json(const std::vector<hull::GzPoint>& points, double sign) {
  json pts = json::array();
  for (const auto& p : points) {
    json j;
    j["heel_deg"] = p.heel_rad * kDegPerRad;
    j["status"] = hull::to_string(p.status);
    j["gz_m"] = sign * p.gz_m;
    j["draft_m"] = p.waterplane_defined ? json(p.waterplane.draft_m) : json(nullptr);
    j["trim_m"] = p.waterplane_defined ? json(p.waterplane.trim_m) : json(nullptr);
    pts.push_back(j);
  }
  return pts;
}

void print_gz_table(const std::vector<hull::GzPoint>& points, double sign) {
  fmt::print("\n{:>10} {:>10} {:>10} {:>10}  {}\n", "heel °", "GZ m", "draft m", "trim m", "status");
  for (const auto& p : points)
    fmt::print("{:10.2f} {:10.4f} {:>10} {:>10}  {}\n", shown(p.heel_rad * kDegPerRad, 2),
               shown(sign * p.gz_m, 4),
               p.waterplane_defined ? fmt::format("{:.4f}", shown(p.waterplane.draft_m, 4)) : "-",
               p.waterplane_defined ? fmt::format("{:.4f}", shown(p.waterplane.trim_m, 4)) : "-",
               hull::to_string(p.status));
}

json damage_json(const compartments::DamageResult& r) {
  const auto& e = r.equilibrium;
  json j;
  j["name"] = r.name;
  j["compartments"] = r.compartments;
  j["status"] = compartments::to_string(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["method"] = r.method == compartments::FloodingMethod::lost_buoyancy ? "lost_buoyancy" : "added_weight";
  j["draft_m"] = e.waterplane.draft_m;
  j["draft_aft_m"] = e.draft_aft_m;
  j["draft_fwd_m"] = e.draft_fwd_m;
  j["heel_deg"] = e.attitude.heel_rad * kDegPerRad;
  j["trim_m"] = e.waterplane.trim_m;
  j["gm_m"] = r.method == compartments::FloodingMethod::added_weight ? r.gm_added_weight_m : e.gm_m;
  j["gm_lost_buoyancy_m"] = e.gm_m;
  j["gm_added_weight_m"] = r.gm_added_weight_m;
  j["gm_intact_displacement_m"] = r.gm_intact_displacement_m;
  j["flood_water_t"] = r.flood_water_t;
  j["gz_max_m"] = r.gz_max_m;
  j["heel_at_gz_max_deg"] = r.heel_at_gz_max_rad * kDegPerRad;
  j["theta_v_deg"] = r.theta_v_rad * kDegPerRad;
  j["theta_v_by"] = r.theta_v_by_opening ? "opening " + r.theta_v_opening
                                         : (r.vanishing_found ? "gz" : "end of computed range");
  j["range_deg"] = r.range_rad * kDegPerRad;
  json ops = json::array();
  for (const auto& o : r.openings) {
    json oj;
    oj["name"] = o.name;
    oj["kind"] = compartments::to_string(o.kind);
    oj["height_above_waterline_m"] = o.height_above_waterline_m;
    oj["immersed"] = o.immersed;
    oj["immersion_heel_deg"] = o.immerses_in_range ? json(o.immersion_heel_rad * kDegPerRad) : json(nullptr);
    ops.push_back(oj);
  }
  j["openings"] = ops;
  j["gz"] = gz_points_json(r.gz, r.heel_direction);
  return j;
}

bool has_answer(const compartments::DamageResult& r) {
  // A ship found to capsize without any floating position (no stable heel at all) has no equilibrium to show.
  return r.status != compartments::DamageStatus::sinks &&
         r.status != compartments::DamageStatus::no_equilibrium &&
         r.equilibrium.status == hull::EquilibriumStatus::converged;
}

compartments::FloodingOptions flooding_options(const std::string& method, const std::string& draught,
                                               const std::string& tanks) {
  compartments::FloodingOptions o;
  if (method == "lost-buoyancy")
    o.method = compartments::FloodingMethod::lost_buoyancy;
  else if (method == "added-weight")
    o.method = compartments::FloodingMethod::added_weight;
  else
    throw InputError("--method " + method, "unknown method", "use lost-buoyancy or added-weight");
  if (draught == "ds")
    o.draught = compartments::Draught::ds;
  else if (draught == "dp")
    o.draught = compartments::Draught::dp;
  else if (draught == "dl")
    o.draught = compartments::Draught::dl;
  else
    throw InputError("--draught " + draught, "unknown draught", "use ds, dp or dl (SOLAS permeabilities)");
  if (tanks == "lose")
    o.breached_tanks_keep_liquid = false;
  else if (tanks == "keep")
    o.breached_tanks_keep_liquid = true;
  else
    throw InputError("--tanks " + tanks, "unknown choice", "use lose or keep");
  return o;
}

void print_damage(const compartments::DamageResult& r) {
  const auto& e = r.equilibrium;
  std::string names;
  for (const auto& c : r.compartments) names += (names.empty() ? "" : ", ") + c;
  fmt::print("damage {} ({}): {}\n", r.name, names, compartments::to_string(r.status));
  if (!r.message.empty()) fmt::print("  {}\n", r.message);
  if (!has_answer(r)) return;
  fmt::print("  draft {:.4f} m (aft {:.4f}, fwd {:.4f}), heel {:.3f}°, trim {:.4f} m\n", e.waterplane.draft_m,
             e.draft_aft_m, e.draft_fwd_m, shown(e.attitude.heel_rad * kDegPerRad, 3),
             shown(e.waterplane.trim_m, 4));
  fmt::print(
      "  GM {:.4f} m (lost buoyancy), {:.4f} m (added weight), {:.4f} m (on the intact displacement);"
      " flood water {:.1f} t\n",
      e.gm_m, r.gm_added_weight_m, r.gm_intact_displacement_m, r.flood_water_t);
  fmt::print("  GZmax {:.4f} m at {:.1f}°, θv {:.2f}° ({}), range {:.2f}°\n", r.gz_max_m,
             r.heel_at_gz_max_rad * kDegPerRad, r.theta_v_rad * kDegPerRad,
             r.theta_v_by_opening
                 ? "opening " + r.theta_v_opening
                 : (r.vanishing_found ? std::string("GZ vanishes") : std::string("end of range")),
             r.range_rad * kDegPerRad);
  for (const auto& o : r.openings)
    if (o.immersed)
      fmt::print("  opening {} ({}) is under water at equilibrium\n", o.name,
                 compartments::to_string(o.kind));
}

int run_gz(const std::string& ship_path, const std::string& loadcase, const std::string& heels,
           const std::string& damage, const compartments::FloodingOptions& fo, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const engine::LoadCase& lc = ship.loadcase(loadcase);
  const std::vector<double> hs = engine::parse_range(heels, "--heel");
  if (!damage.empty()) {
    // Damaged: the curve starts at θe and runs in the direction of the heel; --heel gives 0:STEP:EXTENT.
    if (hs.size() < 2 || hs.front() != 0.0)
      throw InputError("--heel " + heels, "with --damage the heels are measured from the damaged equilibrium",
                       "give 0:STEP:EXTENT, e.g. 0:1:60");
    compartments::FloodingOptions o = fo;
    o.gz_step_deg = hs[1] - hs[0];
    o.gz_extent_deg = hs.back();
    const auto r = engine::damage_stability(ship, lc, ship.damage_case(damage), o);
    if (out.json) {
      json doc;
      doc["ship"] = ship.info.name;
      doc["loadcase"] = lc.name;
      doc["damage"] = damage_json(r);
      json eq;
      eq["status"] = compartments::to_string(r.status);
      eq["draft_m"] = r.equilibrium.waterplane.draft_m;
      eq["heel_deg"] = r.equilibrium.attitude.heel_rad * kDegPerRad;
      eq["trim_m"] = r.equilibrium.waterplane.trim_m;
      eq["gm_m"] = r.equilibrium.gm_m;
      doc["equilibrium"] = eq;
      doc["gz"] = gz_points_json(r.gz, r.heel_direction);
      doc["gz_max_m"] = r.gz_max_m;
      doc["heel_at_gz_max_deg"] = r.heel_at_gz_max_rad * kDegPerRad;
      doc["range_deg"] = r.range_rad * kDegPerRad;
      std::cout << doc.dump(2) << "\n";
    } else if (out.csv) {
      std::cout << "heel_deg,gz_m,draft_m,trim_m,status\n";
      for (const auto& p : r.gz)
        std::cout << fmt::format("{:.10g},{:.10g},{},{},{}\n", p.heel_rad * kDegPerRad,
                                 r.heel_direction * p.gz_m,
                                 p.waterplane_defined ? fmt::format("{:.10g}", p.waterplane.draft_m) : "",
                                 p.waterplane_defined ? fmt::format("{:.10g}", p.waterplane.trim_m) : "",
                                 hull::to_string(p.status));
    } else {
      fmt::print("{} — load case {}\n", ship.info.name, lc.name);
      print_damage(r);
      if (has_answer(r)) print_gz_table(r.gz, r.heel_direction);
    }
    if (!has_answer(r)) {
      std::cerr << "floodline: " << r.message << "\n";
      return kExitNoAnswer;
    }
    return kExitOk;
  }
  const engine::IntactStability r = engine::intact_stability(ship, lc, hs);
  const bool answered = r.equilibrium.status == hull::EquilibriumStatus::converged &&
                        r.gz.status == hull::EquilibriumStatus::converged;
  if (out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["loadcase"] = lc.name;
    doc["equilibrium"] = equilibrium_json(r.equilibrium);
    doc["gz"] = gz_points_json(r.gz.points, 1.0);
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

int run_loadcase(const std::string& ship_path, const std::string& loadcase, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const engine::LoadCase& lc = ship.loadcase(loadcase);
  const compartments::LoadingSummary s = engine::loading_summary(ship, lc);
  const bool answered = s.equilibrium.status == hull::EquilibriumStatus::converged;
  if (out.json || out.csv) {
    json doc;
    doc["ship"] = ship.info.name;
    json l;
    l["name"] = lc.name;
    l["displacement_t"] = s.displacement_t;
    l["lcg_m"] = s.centre_of_gravity_m[0];
    l["tcg_m"] = s.centre_of_gravity_m[1];
    l["vcg_m"] = s.centre_of_gravity_m[2];
    l["free_surface_moment_tm"] = s.free_surface_moment_tm;
    json items = json::array();
    for (const auto& it : lc.condition.items)
      items.push_back({{"name", it.name},
                       {"mass_t", it.mass_t},
                       {"lcg_m", it.centre_m[0]},
                       {"tcg_m", it.centre_m[1]},
                       {"vcg_m", it.centre_m[2]}});
    l["items"] = items;
    json tanks = json::array();
    for (const auto& t : lc.condition.tanks) {
      const auto& c = ship.compartments[t.tank];
      tanks.push_back({{"name", c.name},
                       {"volume_m3", t.volume_m3},
                       {"fill", t.volume_m3 / c.volume_m3},
                       {"density_t_per_m3", t.density_t_per_m3},
                       {"mass_t", t.volume_m3 * t.density_t_per_m3}});
    }
    l["tanks"] = tanks;
    doc["loadcase"] = l;
    json eq = equilibrium_json(s.equilibrium);
    eq["gm_solid_m"] = s.equilibrium.gm_solid_m;
    doc["equilibrium"] = eq;
    std::cout << doc.dump(2) << "\n";
  } else {
    const auto& e = s.equilibrium;
    fmt::print("{} — load case {}\n", ship.info.name, lc.name);
    fmt::print("{:<28} {:>10} {:>9} {:>9} {:>9}\n", "item", "mass t", "LCG m", "TCG m", "VCG m");
    for (const auto& it : lc.condition.items)
      fmt::print("{:<28} {:10.2f} {:9.3f} {:9.3f} {:9.3f}\n", it.name, it.mass_t, it.centre_m[0],
                 shown(it.centre_m[1], 3), it.centre_m[2]);
    for (const auto& t : lc.condition.tanks) {
      const auto& c = ship.compartments[t.tank];
      fmt::print("{:<28} {:10.2f}   (fill {:.1f} %, ρ {} t/m³)\n", "tank " + c.name,
                 t.volume_m3 * t.density_t_per_m3, 100.0 * t.volume_m3 / c.volume_m3, t.density_t_per_m3);
    }
    fmt::print("{:<28} {:10.2f} {:9.3f} {:9.3f} {:9.3f}\n", "total (liquids level)", s.displacement_t,
               s.centre_of_gravity_m[0], shown(s.centre_of_gravity_m[1], 3), s.centre_of_gravity_m[2]);
    fmt::print("free-surface moment {:.1f} t·m\n", s.free_surface_moment_tm);
    fmt::print("equilibrium: {}  draft {:.4f} m (aft {:.4f}, fwd {:.4f}), heel {:.3f}°, trim {:.4f} m\n",
               hull::to_string(e.status), e.waterplane.draft_m, e.draft_aft_m, e.draft_fwd_m,
               shown(e.attitude.heel_rad * kDegPerRad, 3), shown(e.waterplane.trim_m, 4));
    fmt::print("GM fluid {:.4f} m, GM solid {:.4f} m, GMl {:.3f} m\n", e.gm_m, e.gm_solid_m, e.gml_m);
    if (!e.message.empty()) fmt::print("  {}\n", e.message);
  }
  if (!answered) {
    std::cerr << "floodline: " << s.equilibrium.message << "\n";
    return kExitNoAnswer;
  }
  return kExitOk;
}

int run_damage(const std::string& ship_path, const std::string& loadcase, const std::string& case_name,
               bool all, const compartments::FloodingOptions& fo, const OutputFlags& out) {
  if (all == !case_name.empty()) throw InputError("--case/--all", "give exactly one", "--case D or --all");
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const engine::LoadCase& lc = ship.loadcase(loadcase);
  std::vector<const compartments::DamageCase*> cases;
  if (all) {
    if (ship.damage_cases.empty())
      throw InputError(ship_path, "--all: the ship file lists no damage cases",
                       "add them under `damage_cases:`");
    for (const auto& d : ship.damage_cases) cases.push_back(&d);
  } else {
    cases.push_back(&ship.damage_case(case_name));
  }
  std::vector<compartments::DamageResult> results;
  for (const auto* d : cases) results.push_back(engine::damage_stability(ship, lc, *d, fo));
  if (out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["loadcase"] = lc.name;
    json arr = json::array();
    for (const auto& r : results) arr.push_back(damage_json(r));
    doc["cases"] = arr;
    std::cout << doc.dump(2) << "\n";
  } else if (out.csv) {
    std::cout << "name,compartments,status,draft_m,heel_deg,trim_m,gm_m,gz_max_m,theta_v_deg,range_deg\n";
    for (const auto& r : results) {
      std::string names;
      for (const auto& c : r.compartments) names += (names.empty() ? "" : ";") + c;
      std::cout << fmt::format("{},{},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", r.name,
                               names, compartments::to_string(r.status), r.equilibrium.waterplane.draft_m,
                               r.equilibrium.attitude.heel_rad * kDegPerRad, r.equilibrium.waterplane.trim_m,
                               r.equilibrium.gm_m, r.gz_max_m, r.theta_v_rad * kDegPerRad,
                               r.range_rad * kDegPerRad);
    }
  } else {
    fmt::print("{} — load case {}\n\n", ship.info.name, lc.name);
    fmt::print("{:<10} {:<22} {:>22} {:>9} {:>8} {:>8} {:>8} {:>8} {:>7} {:>7}\n", "case", "compartments",
               "status", "draft m", "heel °", "trim m", "GM m", "GZmax m", "θv °", "range °");
    for (const auto& r : results) {
      std::string names;
      for (const auto& c : r.compartments) names += (names.empty() ? "" : ",") + c;
      if (!has_answer(r)) {
        fmt::print("{:<10} {:<22} {:>22}\n", r.name, names, compartments::to_string(r.status));
        continue;
      }
      fmt::print("{:<10} {:<22} {:>22} {:9.4f} {:8.3f} {:8.4f} {:8.4f} {:8.4f} {:7.2f} {:7.2f}\n", r.name,
                 names, compartments::to_string(r.status), r.equilibrium.waterplane.draft_m,
                 shown(r.equilibrium.attitude.heel_rad * kDegPerRad, 3),
                 shown(r.equilibrium.waterplane.trim_m, 4), r.equilibrium.gm_m, r.gz_max_m,
                 r.theta_v_rad * kDegPerRad, r.range_rad * kDegPerRad);
    }
  }
  for (const auto& r : results)
    if (!has_answer(r)) {
      std::cerr << "floodline: damage " << r.name << ": " << r.message << "\n";
      return kExitNoAnswer;
    }
  return kExitOk;
}

namespace fr = floodline::regulations;

// `floodline flood`: a damage case flooded in time through the ship's flood openings.
int run_flood(const std::string& ship_path, const std::string& loadcase, const std::string& case_name,
              const compartments::ProgressiveFloodingOptions& po, double breach_area,
              const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const engine::LoadCase& lc = ship.loadcase(loadcase);
  const compartments::DamageCase& dc = ship.damage_case(case_name);
  if (!(breach_area >= 0.0))
    throw InputError("--breach-area", "must not be negative", "0 floods the breached rooms at once");
  compartments::Breach breach;
  breach.area_m2 = breach_area;
  const compartments::ProgressiveFlooding run = engine::progressive_flooding(ship, lc, dc, po, breach);
  const fr::ShipType type =
      ship.info.type == engine::ShipType::passenger ? fr::ShipType::passenger : fr::ShipType::cargo;
  const fr::IntermediateAssessment a = fr::assess_intermediate_stages(run, type);
  const auto& net = run.network;
  std::vector<std::string> rooms, open, opening_names;
  for (std::size_t i : net.rooms) rooms.push_back(ship.compartments[i].name);
  for (std::size_t i : net.open_to_sea) open.push_back(ship.compartments[i].name);
  for (const auto& o : net.openings) opening_names.push_back(o.name);
  // The two sides as the ship file names them (a room open to the sea is the sea to the network).
  auto sides = [&](const compartments::FloodOpening& o) {
    auto name = [&](int k) {
      return k < 0 ? std::string("sea") : ship.compartments[static_cast<std::size_t>(k)].name;
    };
    for (const auto& f : ship.flood_openings)
      if (f.name == o.name) return std::make_pair(name(f.from), name(f.to));
    return std::make_pair(std::string("sea"), rooms[static_cast<std::size_t>(o.to)]);  // a breach
  };
  if (out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["loadcase"] = lc.name;
    doc["case"] = dc.name;
    doc["status"] = compartments::to_string(run.status);
    doc["message"] = run.message;
    doc["end_time_s"] = run.end_time_s;
    doc["dt_s"] = po.dt_s;
    json nj;
    nj["rooms"] = rooms;
    nj["open_to_sea"] = open;
    json oj = json::array();
    for (const auto& o : net.openings)
      oj.push_back({{"name", o.name},
                    {"kind", compartments::to_string(o.kind)},
                    {"from", sides(o).first},
                    {"to", sides(o).second},
                    {"area_m2", o.area_m2},
                    {"discharge_coefficient", o.discharge_coefficient}});
    nj["openings"] = oj;
    doc["network"] = nj;
    doc["equalisation_time_s"] = run.equalisation_time_s ? json(*run.equalisation_time_s) : json(nullptr);
    doc["s_intermediate"] = a.s_intermediate;
    doc["s_intermediate_reason"] = a.reason;
    json ev = json::array();
    for (const auto& e : run.history.events)
      ev.push_back({{"time_s", e.time_s}, {"opening", e.opening}, {"what", e.what}});
    doc["events"] = ev;
    json hist = json::array();
    for (const auto& st : run.history.states) {
      json h;
      h["time_s"] = st.time_s;
      h["draft_m"] = st.waterplane.draft_m;
      h["heel_deg"] = st.attitude.heel_rad * kDegPerRad;
      h["trim_m"] = st.waterplane.trim_m;
      h["water_m3"] = st.water_m3;
      h["level_m"] = st.level_m;
      h["flow_m3_per_s"] = st.flow_m3_per_s;
      hist.push_back(h);
    }
    doc["history"] = hist;
    json stages = json::array();
    for (const auto& st : run.stages) {
      json sj;
      sj["label"] = st.label;
      sj["time_s"] = st.time_s;
      sj["water_m3"] = st.water_m3;
      sj["result"] = damage_json(st.result);
      stages.push_back(sj);
    }
    doc["stages"] = stages;
    std::cout << doc.dump(2) << "\n";
  } else if (out.csv) {
    std::cout << "time_s,draft_m,heel_deg,trim_m";
    for (const auto& r : rooms) std::cout << ",water_m3:" << r << ",level_m:" << r;
    for (const auto& o : opening_names) std::cout << ",flow_m3_per_s:" << o;
    std::cout << "\n";
    for (const auto& st : run.history.states) {
      std::cout << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g}", st.time_s, st.waterplane.draft_m,
                               st.attitude.heel_rad * kDegPerRad, st.waterplane.trim_m);
      for (std::size_t i = 0; i < rooms.size(); ++i)
        std::cout << fmt::format(",{:.10g},{:.10g}", st.water_m3[i], st.level_m[i]);
      for (double q : st.flow_m3_per_s) std::cout << fmt::format(",{:.10g}", q);
      std::cout << "\n";
    }
  } else {
    fmt::print("{} — load case {}, damage {}: {} after {:.1f} s ({})\n", ship.info.name, lc.name, dc.name,
               compartments::to_string(run.status), run.end_time_s, run.message);
    auto list = [](const std::vector<std::string>& v) {
      std::string t;
      for (const auto& x : v) t += (t.empty() ? "" : ", ") + x;
      return t.empty() ? std::string("none") : t;
    };
    fmt::print("  open to the sea at once: {}; rooms flooding in time: {}\n", list(open), list(rooms));
    for (const auto& o : net.openings)
      fmt::print("  opening {:<16} {:<14} {} → {}, {:.3f} m², Cd {:.3f}\n", o.name,
                 compartments::to_string(o.kind), sides(o).first, sides(o).second, o.area_m2,
                 o.discharge_coefficient);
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
      const double water = r.flood_water_t;
      const bool final_stage = k + 1 == run.stages.size();
      std::string s_int = "";
      if (!final_stage && r.status == compartments::DamageStatus::survives)
        s_int = fmt::format("{:.4f}",
                            fr::s_intermediate(r.gz_max_m, r.range_rad * kDegPerRad,
                                               std::abs(r.equilibrium.attitude.heel_rad) * kDegPerRad, type));
      if (!has_answer(r)) {
        fmt::print("{:<34} {:8.1f} {:10.1f} {:>9}\n", st.label, st.time_s, water,
                   compartments::to_string(r.status));
        continue;
      }
      fmt::print("{:<34} {:8.1f} {:10.1f} {:9.4f} {:8.3f} {:8.4f} {:8.4f} {:8.4f} {:7.2f} {:>6}\n", st.label,
                 st.time_s, water, r.equilibrium.waterplane.draft_m,
                 shown(r.equilibrium.attitude.heel_rad * kDegPerRad, 3),
                 shown(r.equilibrium.waterplane.trim_m, 4), r.equilibrium.gm_m, r.gz_max_m,
                 r.range_rad * kDegPerRad, s_int);
    }
    fmt::print("\ns_intermediate (SOLAS II-1/7-2.2, {} ship) = {:.4f}{}\n",
               type == fr::ShipType::passenger ? "passenger" : "cargo", a.s_intermediate,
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

json case_json(const engine::Ship& ship, const fr::GeneratedCase& g) {
  json j;
  j["zones"] = {g.first_zone, g.last_zone};
  j["side"] = fr::to_string(g.side);
  j["barrier"] = g.barrier;
  j["b_m"] = g.b_m;
  json names = json::array();
  for (std::size_t i : g.compartments) names.push_back(ship.compartments[i].name);
  j["compartments"] = names;
  j["p"] = g.p;
  j["r"] = g.r;
  return j;
}

const char* draught_name(compartments::Draught d) {
  return d == compartments::Draught::ds ? "ds" : d == compartments::Draught::dp ? "dp" : "dl";
}

std::string zone_text(const fr::GeneratedCase& g) {
  return g.first_zone == g.last_zone ? std::to_string(g.first_zone)
                                     : std::to_string(g.first_zone) + "-" + std::to_string(g.last_zone);
}

std::string names_text(const engine::Ship& ship, const std::vector<std::size_t>& idx) {
  std::string s;
  for (std::size_t i : idx) s += (s.empty() ? "" : ",") + ship.compartments[i].name;
  return s.empty() ? "-" : s;
}

int run_cases(const std::string& ship_path, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const auto cases = engine::generated_cases(ship);
  double sum = 0;
  for (const auto& g : cases) sum += g.p;
  if (out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    json arr = json::array();
    for (const auto& g : cases) arr.push_back(case_json(ship, g));
    doc["cases"] = arr;
    doc["sum_p"] = sum;
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  fmt::print("{} — {} damage cases (SOLAS II-1/7-1), Σp = {:.12f}\n\n", ship.info.name, cases.size(), sum);
  fmt::print("{:>7} {:>10} {:>8} {:>8} {:>12} {:>10}  {}\n", "zones", "side", "barrier", "b m", "p", "r",
             "compartments");
  for (const auto& g : cases)
    fmt::print("{:>7} {:>10} {:>8} {:8.3f} {:12.8f} {:10.6f}  {}\n", zone_text(g), fr::to_string(g.side),
               g.barrier, g.b_m, g.p, g.r, names_text(ship, g.compartments));
  return kExitOk;
}

int run_index(const std::string& ship_path, const std::string& edition, int threads, const OutputFlags& out) {
  std::optional<fr::Edition> ed;
  if (edition == "2009")
    ed = fr::Edition::solas2009;
  else if (edition == "2020")
    ed = fr::Edition::solas2020;
  else if (!edition.empty())
    throw InputError("--edition " + edition, "unknown edition", "use 2009 or 2020");
  if (threads < 0) throw InputError("--threads", "must not be negative", "0 uses every core");
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  fr::IndexOptions o;
  o.threads = threads;
  o.progress = !out.json && !out.csv;
  const fr::IndexResult r = engine::subdivision_index(ship, ed, o);
  if (out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["edition"] = engine::subdivision_data(ship, ed).edition == fr::Edition::solas2020 ? "2020" : "2009";
    doc["required_index"] = r.required_index;
    doc["attained_index"] = r.attained_index;
    doc["passes"] = r.passes;
    if (!r.reason.empty()) doc["reason"] = r.reason;
    json partial;
    for (const auto& p : r.partial)
      partial[draught_name(p.draught)] = {
          {"loadcase", p.loadcase}, {"draft_m", p.draft_m}, {"index", p.index}, {"floor", p.floor}};
    doc["partial"] = partial;
    json arr = json::array();
    for (const auto& c : r.results) {
      const fr::GeneratedCase& g = r.cases[c.case_index];
      json j = case_json(ship, g);
      j["draught"] = draught_name(c.draught);
      j["v"] = c.v;
      j["s"] = c.s;
      j["contribution"] = c.contribution;
      j["status"] = compartments::to_string(c.status);
      j["theta_e_deg"] = c.theta_e_deg;
      j["gz_max_m"] = c.gz_max_m;
      j["range_deg"] = c.range_deg;
      j["gz_stopped_at_targets"] = c.gz_stopped_at_targets;
      j["s_intermediate"] = c.s_intermediate;
      j["equalisation_time_s"] = c.equalisation_time_s ? json(*c.equalisation_time_s) : json(nullptr);
      json final_names = json::array();
      for (std::size_t i : c.final_set) final_names.push_back(ship.compartments[i].name);
      j["final_compartments"] = final_names;
      json levels = json::array();
      for (const auto& l : c.levels) {
        json names = json::array();
        for (std::size_t i : l.governing) names.push_back(ship.compartments[i].name);
        levels.push_back({{"h_m", l.h_m}, {"v", l.v}, {"s_min", l.s_min}, {"governing", names}});
      }
      j["levels"] = levels;
      arr.push_back(j);
    }
    doc["cases"] = arr;
    doc["flooding_calculations"] = r.evaluations;
    std::cout << doc.dump(2) << "\n";
  } else if (out.csv) {
    std::cout << "draught,zones,side,barrier,b_m,compartments,p,r,v,s,contribution,status,theta_e_deg,gz_max_"
                 "m,range_deg\n";
    for (const auto& c : r.results) {
      const fr::GeneratedCase& g = r.cases[c.case_index];
      std::string names = names_text(ship, g.compartments);
      std::replace(names.begin(), names.end(), ',', ';');
      std::cout << fmt::format(
          "{},{},{},{},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{:.10g},{:.10g},{:.10g}\n",
          draught_name(c.draught), zone_text(g), fr::to_string(g.side), g.barrier, g.b_m, names, g.p, g.r,
          c.v, c.s, c.contribution, compartments::to_string(c.status), c.theta_e_deg, c.gz_max_m,
          c.range_deg);
    }
  } else {
    fmt::print("{} — SOLAS II-1 Part B-1 subdivision index\n\n", ship.info.name);
    fmt::print("{:<8} {:<10} {:>9} {:>9} {:>9}  {:>10} {:>10}\n", "draught", "loadcase", "d m", "A_c",
               "floor", "cases", "");
    for (const auto& p : r.partial)
      fmt::print("{:<8} {:<10} {:9.3f} {:9.5f} {:9.5f}  {:>10}\n", draught_name(p.draught), p.loadcase,
                 p.draft_m, p.index, p.floor, p.index >= p.floor ? "ok" : "BELOW");
    fmt::print("\nA = {:.5f}   R = {:.5f}   {}\n", r.attained_index, r.required_index,
               r.passes ? "PASSES" : "FAILS");
    if (!r.reason.empty()) fmt::print("  {}\n", r.reason);
    fmt::print("{} damage cases, {} flooding calculations\n\n", r.cases.size(), r.evaluations);
    fmt::print(
        "GZ curves stop once GZ has stayed positive over 16° and reached 0.12 m (s is then capped):\n"
        "GZmax and range marked ≥ are at least the value shown.\n\n");
    fmt::print("{:<3} {:>7} {:>10} {:>3} {:>7} {:>10} {:>6} {:>7} {:>10} {:>7} {:>8} {:>7}  {}\n", "d",
               "zones", "side", "k", "b m", "p", "v", "s", "p·v·s", "θe °", "GZmax m", "range °",
               "compartments");
    for (const auto& c : r.results) {
      const fr::GeneratedCase& g = r.cases[c.case_index];
      const char* at_least = c.gz_stopped_at_targets ? "≥" : " ";
      fmt::print(
          "{:<3} {:>7} {:>10} {:>3} {:7.3f} {:10.7f} {:6.4f} {:7.5f} {:10.7f} {:7.2f} {}{:7.4f} {}{:6.2f}  "
          "{}\n",
          draught_name(c.draught), zone_text(g), fr::to_string(g.side), g.barrier, g.b_m, g.p, c.v, c.s,
          c.contribution, c.theta_e_deg, at_least, c.gz_max_m, at_least, c.range_deg,
          names_text(ship, g.compartments));
    }
  }
  return kExitOk;
}

namespace dyn = floodline::engine::dynamics;

json complex_json(const std::complex<double>& z) {
  return json::array({z.real(), z.imag()});
}

int run_floquet(const dyn::MathieuParameters& p, int steps, const OutputFlags& out) {
  dyn::FloquetOptions o;
  o.steps_per_period = steps;
  const dyn::FloquetResult r = dyn::floquet(p, o);
  if (out.json) {
    json doc;
    doc["alpha"] = p.alpha;
    doc["gamma"] = p.gamma;
    doc["mu"] = p.mu;
    doc["multipliers"] = json::array({complex_json(r.multipliers[0]), complex_json(r.multipliers[1])});
    doc["max_modulus"] = r.max_modulus;
    doc["growth_per_period"] = r.growth_per_period;
    doc["stable"] = r.stable();
    doc["verdict"] = dyn::to_string(r.verdict);
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  fmt::print("damped Mathieu φ'' + μφ' + (α + γ cos τ)φ = 0 with α = {}, γ = {}, μ = {}\n", p.alpha, p.gamma,
             p.mu);
  for (const auto& z : r.multipliers)
    fmt::print("  multiplier {:+.12f} {:+.12f} i   |ρ| = {:.12f}\n", z.real(), z.imag(), std::abs(z));
  fmt::print("max |ρ| = {:.12f}, growth {:.6f} per period: {}\n", r.max_modulus, r.growth_per_period,
             dyn::to_string(r.verdict));
  return kExitOk;
}

// Runs `work` while a progress bar with an estimate of the time left is drawn on stderr from `done` out of
// `total` — on a terminal only, never with --json or --csv output to a pipe.
template <class F>
auto with_progress(const char* what, int total, std::atomic<int>& done, bool quiet, F&& work) {
  const bool bar = !quiet && isatty(fileno(stderr)) != 0 && total > 0;
  std::atomic<bool> stop{false};
  std::thread monitor;
  if (bar)
    monitor = std::thread([&] {
      const auto start = std::chrono::steady_clock::now();
      while (!stop) {
        const double f = std::min(1.0, static_cast<double>(done) / total);
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::cerr << fmt::format("\r[{:<30}] {} {}/{} {:>6.0f} s left",
                                 std::string(static_cast<int>(30 * f), '#'), what, int(done), total,
                                 f > 0 ? el * (1 - f) / f : 0.0)
                  << std::flush;
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
      }
      std::cerr << "\r" << std::string(80, ' ') << "\r" << std::flush;
    });
  auto result = work();
  stop = true;
  if (monitor.joinable()) monitor.join();
  return result;
}

int run_chart(const std::string& alphas, const std::string& gammas, double mu, int steps, int threads,
              bool ship_terms, double zeta, const OutputFlags& out) {
  const auto a = engine::parse_range(alphas, "--alpha");
  const auto g = engine::parse_range(gammas, "--gamma");
  dyn::ChartGrid grid;
  grid.alpha_min = a.front();
  grid.alpha_max = a.back();
  grid.alpha_points = static_cast<int>(a.size());
  grid.gamma_min = g.front();
  grid.gamma_max = g.back();
  grid.gamma_points = static_cast<int>(g.size());
  grid.mu = mu;
  grid.steps_per_period = steps;
  grid.threads = threads;
  grid.ship_terms = ship_terms;
  grid.zeta = zeta;
  std::atomic<int> rows_done{0};
  grid.rows_done = &rows_done;
  const dyn::Chart c = with_progress("chart rows", grid.gamma_points, rows_done, out.json,
                                     [&] { return dyn::ince_strutt_chart(grid); });
  const char* x_name = ship_terms ? "frequency_ratio" : "alpha";
  const char* y_name = ship_terms ? "gm_ratio" : "gamma";
  if (out.json) {
    json doc;
    doc["mu"] = mu;
    json av = json::array(), gv = json::array(), rows = json::array();
    for (int i = 0; i < grid.alpha_points; ++i) av.push_back(c.alpha(i));
    for (int j = 0; j < grid.gamma_points; ++j) {
      gv.push_back(c.gamma(j));
      json row = json::array();
      for (int i = 0; i < grid.alpha_points; ++i) row.push_back(c.at(i, j));
      rows.push_back(row);
    }
    doc[x_name] = av;
    doc[y_name] = gv;
    doc["max_modulus"] = rows;  // [gamma index][alpha index]
    std::cout << doc.dump() << "\n";
    return kExitOk;
  }
  std::cout << x_name << "," << y_name << ",max_modulus,stable\n";
  for (int j = 0; j < grid.gamma_points; ++j)
    for (int i = 0; i < grid.alpha_points; ++i)
      std::cout << fmt::format("{:.10g},{:.10g},{:.12g},{}\n", c.alpha(i), c.gamma(j), c.at(i, j),
                               c.at(i, j) <= 1.0 ? 1 : 0);
  return kExitOk;
}

int run_gm_table(const std::string& ship_path, const std::string& which, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  if (ship.damage_cases.empty())
    throw InputError(ship_path, "the ship file lists no damage cases", "add damage_cases");
  const dyn::GmTable t = engine::damage_gm_table(ship, engine::parse_damaged_gm(which, "--gm " + which));
  if (out.csv) {
    std::cout << engine::gm_table_csv(t);
    return 0;
  }
  if (out.json) {
    json j;
    j["ship"] = ship.info.name;
    j["damaged_gm"] = which;
    j["loadcases"] = t.loadcases;
    j["intact_gm_m"] = t.intact_gm_m;
    json rows = json::array();
    for (const auto& r : t.rows) {
      json gm = json::array();
      for (double g : r.gm_m) gm.push_back(std::isfinite(g) ? json(g) : json(nullptr));
      rows.push_back({{"case", r.damage_case}, {"compartments", r.compartment}, {"gm_m", gm}});
    }
    j["rows"] = rows;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("{}: GM (m) intact and after each damage case ({})\n{:<8}{:<10}", ship.info.name, which, "case",
             "tanks");
  for (const auto& l : t.loadcases) fmt::print("{:>9}", l);
  fmt::print("\n{:<18}", "Intact");
  for (double g : t.intact_gm_m) fmt::print("{:>9.3f}", g);
  fmt::print("\n");
  for (const auto& r : t.rows) {
    fmt::print("{:<8}{:<10}", r.damage_case, r.compartment);
    for (double g : r.gm_m) fmt::print("{:>9}", std::isfinite(g) ? fmt::format("{:.3f}", g) : "sinks");
    fmt::print("\n");
  }
  return 0;
}

int run_calibrate(const std::string& ship_path, const std::string& plan_path, const std::string& output,
                  bool evaluate_only, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const engine::CalibrationPlan plan = engine::read_calibration_plan(plan_path, ship);
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto outcome =
      engine::run_calibration_plan(ship, plan, evaluate_only, [&](const engine::GroupOutcome& g) {
        std::cerr << fmt::format("{}sweep {} {:<14} {:>5} evaluations, Σw·r² = {:.3e} ({})", tty ? "\r" : "",
                                 g.sweep, g.name, g.evaluations, g.weighted_sum_of_squares,
                                 engine::to_string(g.status))
                  << (tty ? "   " : "\n") << std::flush;
      });
  if (tty && !evaluate_only) std::cerr << "\n";
  json j;
  j["ship"] = ship_path;
  j["plan"] = plan_path;
  j["damaged_gm"] = engine::to_string(plan.damaged_gm);
  json params = json::array();
  for (const auto& [name, value] : outcome.parameters) params.push_back({{"name", name}, {"value", value}});
  j["parameters"] = params;
  json targets = json::array();
  double sum_abs = 0.0, max_abs = 0.0;
  for (const auto& t : outcome.targets) {
    const double r = t.computed - t.value;
    targets.push_back({{"group", t.group},
                       {"name", t.name},
                       {"value", t.value},
                       {"computed", std::isfinite(t.computed) ? json(t.computed) : json(nullptr)},
                       {"residual", std::isfinite(r) ? json(r) : json(nullptr)}});
    const double a = std::isfinite(r) ? std::abs(r) : std::numeric_limits<double>::infinity();
    sum_abs += a;
    max_abs = std::max(max_abs, a);
  }
  j["targets"] = targets;
  const double mean_abs =
      outcome.targets.empty() ? 0.0 : sum_abs / static_cast<double>(outcome.targets.size());
  j["mean_abs_residual"] = mean_abs;
  j["max_abs_residual"] = max_abs;
  json groups = json::array();
  for (const auto& g : outcome.groups)
    groups.push_back({{"name", g.name},
                      {"sweep", g.sweep},
                      {"status", engine::to_string(g.status)},
                      {"evaluations", g.evaluations},
                      {"weighted_sum_of_squares", g.weighted_sum_of_squares}});
  j["groups"] = groups;
  if (!output.empty()) {
    std::ofstream f(output);
    if (!f.good()) throw InputError(output, "cannot write the result", "check the folder exists");
    f << j.dump(2) << "\n";
  }
  if (out.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("{:<16}{:<18}{:>10}{:>10}{:>10}\n", "group", "target", "value", "computed", "residual");
  for (const auto& t : outcome.targets)
    fmt::print("{:<16}{:<18}{:>10.3f}{:>10.4f}{:>+10.4f}\n", t.group, t.name, t.value, t.computed,
               t.computed - t.value);
  fmt::print("{} targets: mean |residual| {:.4f}, max {:.4f}\n", outcome.targets.size(), mean_abs, max_abs);
  return 0;
}

int run_report(const std::string& ship_path, const std::string& dir, const std::string& damage_lc,
               bool no_index, double omega, double alpha, const std::string& which, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  engine::ReportOptions o;
  o.output_dir = dir;
  o.damage_loadcase = damage_lc;
  o.index = !no_index;
  if (omega > 0) o.omega_rad_s = omega;
  if (alpha > 0) o.alpha = alpha;
  o.damaged_gm = engine::parse_damaged_gm(which, "--gm " + which);
  const bool bar = !out.json && isatty(fileno(stderr)) != 0;
  const auto start = std::chrono::steady_clock::now();
  if (bar)
    o.progress = [&](const std::string& step, int done, int total) {
      const double f = total > 0 ? static_cast<double>(done - 1) / total : 0.0;
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const int w = static_cast<int>(30 * f);
      std::cerr << fmt::format("\r[{:<30}] {}/{} {:<32.32} {:>5.0f} s left", std::string(w, '#'), done, total,
                               step, f > 0 ? el * (1 - f) / f : 0.0)
                << std::flush;
    };
  const engine::ReportResult r = engine::write_report(ship, o);
  if (bar) std::cerr << "\r" << std::string(90, ' ') << "\r";
  if (out.json) {
    json j;
    j["html"] = r.html_path;
    j["json"] = r.json_path;
    json f = json::array();
    for (const auto& x : r.figures) f.push_back({{"id", x.id}, {"title", x.title}, {"svg", x.svg_file}});
    j["figures"] = f;
    j["notes"] = r.notes;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  fmt::print("report: {}\n{} figures, data in {}/data, figures in {}/figures\n", r.html_path,
             r.figures.size(), dir, dir);
  for (const auto& n : r.notes) fmt::print("note: {}\n", n);
  return 0;
}

int run_gamma(const std::string& ship_path, const std::string& table_path, double alpha,
              const std::string& which, const OutputFlags& out) {
  if (ship_path.empty() == table_path.empty())
    throw InputError("roll gamma", "give either a ship file or --gm-table",
                     "e.g. --gm-table table5_gm_damage.csv");
  dyn::GmTable table;
  if (!table_path.empty()) {
    table = dyn::read_gm_table(table_path);
  } else {
    // GMs from the damage engine: every load case intact and with every listed damage case.
    const engine::Ship ship = engine::load_ship(ship_path);
    print_warnings(ship);
    if (ship.damage_cases.empty())
      throw InputError(ship_path, "the ship file lists no damage cases", "add damage_cases");
    table = engine::damage_gm_table(ship, engine::parse_damaged_gm(which, "--gm " + which));
  }
  const auto lcs = dyn::gamma_maxima(table, alpha);
  if (out.json) {
    json doc;
    doc["alpha"] = alpha;
    json arr = json::array();
    for (const auto& lc : lcs) {
      json j;
      j["name"] = lc.loadcase;
      j["gm_intact_m"] = lc.gm_intact_m;
      json cs = json::array();
      for (const auto& c : lc.cases)
        cs.push_back(
            {{"name", c.damage_case}, {"compartment", c.compartment}, {"gm_m", c.gm_m}, {"gamma", c.gamma}});
      j["cases"] = cs;
      j["max"] = {{"case", lc.max.damage_case}, {"compartment", lc.max.compartment}, {"gamma", lc.max.gamma}};
      arr.push_back(j);
    }
    doc["loadcases"] = arr;
    std::cout << doc.dump(2) << "\n";
    return kExitOk;
  }
  fmt::print("γ = α·|GM_intact − GM_damaged|/GM_intact with α = {}\n\n{:<10} {:>12} {:>10} {:>14} {:>8}\n",
             alpha, "load case", "GM intact m", "max case", "compartment", "γ max");
  for (const auto& lc : lcs)
    fmt::print("{:<10} {:12.3f} {:>10} {:>14} {:8.4f}\n", lc.loadcase, lc.gm_intact_m, lc.max.damage_case,
               lc.max.compartment, lc.max.gamma);
  return kExitOk;
}

struct ModelFlags {
  std::string model = "cubic";
  std::string ship, loadcase, damage;  // --model gz
  double omega0 = 1.0, phi_v = 1.0, phi1 = 0.0, phi2 = 0.0, zeta = -1.0, damping = -1.0;
  double forcing = 0.0, omega = 1.0, bias = 0.0, parametric = 0.0;
  double x0 = 0.0, v0 = 0.0;
};

dyn::RollModel make_model(const ModelFlags& f) {
  if (f.zeta >= 0 && f.damping >= 0) throw InputError("--zeta/--damping", "both given", "give one of them");
  const double beta = f.damping >= 0 ? f.damping : f.zeta >= 0 ? 2.0 * f.zeta * f.omega0 : 0.0;
  if (f.zeta < -1.0 || (f.damping < 0 && f.damping != -1.0) || (f.zeta < 0 && f.zeta != -1.0))
    throw InputError("--zeta/--damping", "negative damping", "give a damping >= 0");
  dyn::RollModel m;
  if (f.model == "gz") {
    if (f.ship.empty() || f.loadcase.empty())
      throw InputError("--model gz", "needs --ship SHIP and --loadcase LC",
                       "name the ship file and the load case");
    if (f.damping >= 0 || f.zeta >= 0)
      throw InputError("--model gz", "the damping comes from the ship file's roll: section",
                       "drop --zeta/--damping");
    const engine::Ship ship = engine::load_ship(f.ship);
    print_warnings(ship);
    m = engine::roll_model_from_ship(ship, ship.loadcase(f.loadcase),
                                     f.damage.empty() ? nullptr : &ship.damage_case(f.damage), f.omega);
  } else if (f.model == "cubic") {
    m = dyn::softening_cubic(f.omega0, f.phi_v, beta);
  } else if (f.model == "quintic") {
    m = dyn::quintic_eq15(f.omega0, f.phi1, f.phi2, beta);
  } else if (f.model == "linear") {
    if (!(f.omega0 > 0)) throw InputError("--omega0", "must be positive", "give ω0 > 0");
    m.c1 = f.omega0 * f.omega0;
    m.damping = beta;
    m.capsize_angle = f.phi_v;
  } else {
    throw InputError("--model " + f.model, "unknown restoring model", "use linear, cubic or quintic");
  }
  m.forcing = f.forcing;
  m.frequency = f.omega;
  m.bias = f.bias;
  m.parametric = f.parametric;
  m.validate();
  return m;
}

void add_model_flags(CLI::App* c, ModelFlags& f) {
  c->add_option(
       "--model", f.model,
       "restoring: linear, cubic (softening, φv), quintic (Eq. 15, φ1, φ2) or gz (fitted to a ship's GZ)")
      ->capture_default_str();
  c->add_option("--ship", f.ship, "ship file for --model gz (GZ, inertia and damping from it)");
  c->add_option("--loadcase", f.loadcase, "load case for --model gz");
  c->add_option("--damage", f.damage, "damage case for --model gz: the restoring of the flooded ship");
  c->add_option("--omega0", f.omega0, "natural roll frequency ω0, rad/s")->capture_default_str();
  c->add_option("--phi-v", f.phi_v, "vanishing (capsize) angle, rad, cubic/linear")->capture_default_str();
  c->add_option("--phi1", f.phi1, "first vanishing-angle parameter, rad (quintic)");
  c->add_option("--phi2", f.phi2, "second vanishing-angle parameter, rad (quintic)");
  c->add_option("--zeta", f.zeta, "damping ratio ζ (β = 2ζω0)");
  c->add_option("--damping", f.damping, "damping coefficient β directly");
  c->add_option("--forcing", f.forcing, "excitation amplitude P, rad/s²")->capture_default_str();
  c->add_option("--omega", f.omega, "excitation frequency ω, rad/s")->capture_default_str();
  c->add_option("--bias", f.bias, "constant moment U (flooding), rad/s²")->capture_default_str();
  c->add_option("--parametric", f.parametric, "h: restoring varies as (1 + h cos ωt)")->capture_default_str();
  c->add_option("--x0", f.x0, "initial roll angle, rad")->capture_default_str();
  c->add_option("--v0", f.v0, "initial roll rate, rad/s")->capture_default_str();
}

int run_simulate(const ModelFlags& f, double periods, int samples, const OutputFlags& out) {
  const dyn::RollModel m = make_model(f);
  const dyn::History h = dyn::simulate(m, {f.x0, f.v0}, periods, samples);
  if (out.json) {
    json doc, t = json::array(), x = json::array(), v = json::array();
    for (const auto& p : h.points) {
      t.push_back(p.t);
      x.push_back(p.phi);
      v.push_back(p.rate);
    }
    doc["time_s"] = t;
    doc["roll_rad"] = x;
    doc["rate_rad_per_s"] = v;
    doc["capsized"] = h.capsized;
    if (h.capsized) doc["capsize_time_s"] = h.capsize_time;
    std::cout << doc.dump() << "\n";
  } else {
    std::cout << "time_s,roll_rad,rate_rad_per_s\n";
    for (const auto& p : h.points) std::cout << fmt::format("{:.10g},{:.10g},{:.10g}\n", p.t, p.phi, p.rate);
    if (h.capsized) std::cerr << "floodline: capsized at t = " << h.capsize_time << " s\n";
  }
  return kExitOk;
}

int run_poincare(const ModelFlags& f, int transient, int count, const OutputFlags& out) {
  const dyn::RollModel m = make_model(f);
  const auto pts = dyn::poincare(m, {f.x0, f.v0}, transient, count);
  const int period = dyn::detect_period(pts);
  if (out.json) {
    json doc, arr = json::array();
    for (const auto& p : pts) arr.push_back({p.phi, p.rate});
    doc["points"] = arr;
    doc["period"] = period;
    doc["capsized"] = pts.size() < static_cast<std::size_t>(count);
    std::cout << doc.dump() << "\n";
  } else {
    std::cout << "roll_rad,rate_rad_per_s\n";
    for (const auto& p : pts) std::cout << fmt::format("{:.12g},{:.12g}\n", p.phi, p.rate);
    std::cerr << "period "
              << (period ? std::to_string(period) : std::string("none up to 16 (quasi-periodic or chaotic)"))
              << "\n";
  }
  return kExitOk;
}

int run_bifurcation(const ModelFlags& f, const std::string& range, int transient, int count,
                    const OutputFlags& out) {
  const dyn::RollModel m = make_model(f);
  const auto slices = dyn::bifurcation(m, engine::parse_range(range, "--forcing-range"), transient, count);
  if (out.json) {
    json doc, arr = json::array();
    for (const auto& s : slices)
      arr.push_back({{"forcing", s.forcing}, {"roll_rad", s.phi}, {"capsized", s.capsized}});
    doc["slices"] = arr;
    std::cout << doc.dump() << "\n";
  } else {
    std::cout << "forcing,roll_rad,capsized\n";
    for (const auto& s : slices)
      for (double x : s.phi)
        std::cout << fmt::format("{:.10g},{:.12g},{}\n", s.forcing, x, s.capsized ? 1 : 0);
  }
  return kExitOk;
}

int run_lyapunov(const ModelFlags& f, int transient, int periods, const OutputFlags& out) {
  const dyn::RollModel m = make_model(f);
  const dyn::Lyapunov l = dyn::lyapunov(m, {f.x0, f.v0}, transient, periods);
  if (out.json) {
    std::cout << json{{"largest_per_s", l.largest},
                      {"sum_per_s", l.sum},
                      {"expected_sum_per_s", -m.damping},
                      {"capsized", l.capsized}}
                     .dump(2)
              << "\n";
  } else {
    fmt::print("largest Lyapunov exponent {:.6f} per unit time; λ1 + λ2 = {:.9f} (must be −β = {:.9f}){}\n",
               l.largest, l.sum, -m.damping, l.capsized ? "; CAPSIZED before the end" : "");
  }
  return kExitOk;
}

dyn::BasinGrid basin_grid(const std::string& phis, const std::string& rates, int periods, int steps,
                          int threads) {
  const auto a = engine::parse_range(phis, "--phi"), b = engine::parse_range(rates, "--rate");
  dyn::BasinGrid g;
  g.phi_min = a.front();
  g.phi_max = a.back();
  g.phi_points = static_cast<int>(a.size());
  g.rate_min = b.front();
  g.rate_max = b.back();
  g.rate_points = static_cast<int>(b.size());
  g.periods = periods;
  g.steps_per_period = steps;
  g.threads = threads;
  return g;
}

int run_basin(const ModelFlags& f, const dyn::BasinGrid& g, const OutputFlags& out) {
  const dyn::RollModel m = make_model(f);
  std::atomic<int> rows_done{0};
  dyn::BasinGrid grid = g;
  grid.rows_done = &rows_done;
  const dyn::Basin b = with_progress("basin rows", g.rate_points, rows_done, out.json,
                                     [&] { return dyn::safe_basin(m, grid); });
  if (out.json) {
    json rows = json::array();
    for (int j = 0; j < g.rate_points; ++j) {
      json row = json::array();
      for (int i = 0; i < g.phi_points; ++i)
        row.push_back(b.safe[static_cast<std::size_t>(j) * g.phi_points + i]);
      rows.push_back(row);
    }
    std::cout << json{{"safe_fraction", b.safe_fraction}, {"safe", rows}}.dump() << "\n";
  } else {
    std::cout << "roll_rad,rate_rad_per_s,safe\n";
    for (int j = 0; j < g.rate_points; ++j)
      for (int i = 0; i < g.phi_points; ++i)
        std::cout << fmt::format("{:.8g},{:.8g},{}\n",
                                 g.phi_min + (g.phi_max - g.phi_min) * i / (g.phi_points - 1),
                                 g.rate_min + (g.rate_max - g.rate_min) * j / (g.rate_points - 1),
                                 int(b.safe[static_cast<std::size_t>(j) * g.phi_points + i]));
  }
  return kExitOk;
}

int run_integrity(const ModelFlags& f, const dyn::BasinGrid& g, const std::string& range,
                  const OutputFlags& out) {
  const dyn::RollModel m = make_model(f);
  const auto forcings = engine::parse_range(range, "--forcing-range");
  std::atomic<int> rows{0};
  dyn::BasinGrid grid = g;
  grid.rows_done = &rows;
  const int total = g.rate_points * (static_cast<int>(forcings.size()) + 1);  // + the unforced basin
  const auto curve = with_progress("basin rows", total, rows, out.json,
                                   [&] { return dyn::integrity_curve(m, grid, forcings); });
  json doc, arr = json::array();
  for (const auto& p : curve) arr.push_back({{"forcing", p.forcing}, {"integrity", p.integrity}});
  doc["curve"] = arr;
  if (f.model == "cubic") {
    // In x = φ/φv, s = ω0 t: β' = β/ω0, ω' = ω/ω0, F = P/(ω0² φv) (verification.md §5).
    const double fm =
        dyn::melnikov_softening(m.damping / f.omega0, f.omega / f.omega0) * f.omega0 * f.omega0 * f.phi_v;
    doc["melnikov_forcing"] = fm;
  }
  if (out.json) {
    std::cout << doc.dump(2) << "\n";
  } else {
    std::cout << "forcing,integrity\n";
    for (const auto& p : curve) std::cout << fmt::format("{:.10g},{:.10g}\n", p.forcing, p.integrity);
    if (doc.contains("melnikov_forcing"))
      std::cerr << "Melnikov threshold P = " << doc["melnikov_forcing"] << "\n";
  }
  return kExitOk;
}

int run_boundary(const ModelFlags& f, const std::string& omegas, double p_max, int periods,
                 const OutputFlags& out) {
  const dyn::RollModel m = make_model(f);
  const auto b = dyn::capsize_boundary(m, engine::parse_range(omegas, "--omega-range"), p_max, periods);
  if (out.json) {
    json arr = json::array();
    for (const auto& p : b)
      arr.push_back(
          {{"omega", p.frequency}, {"forcing", p.forcing}, {"capsizes_below_max", p.capsizes_below_max}});
    std::cout << json{{"boundary", arr}}.dump(2) << "\n";
  } else {
    std::cout << "omega,forcing,capsizes_below_max\n";
    for (const auto& p : b)
      std::cout << fmt::format("{:.8g},{:.8g},{}\n", p.frequency, p.forcing, p.capsizes_below_max ? 1 : 0);
  }
  return kExitOk;
}

int run_mathieu(const std::string& ship_path, const std::string& loadcase, const std::string& damage,
                double omega, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  if (!ship.roll)
    throw InputError(ship_path, "the ship file has no `roll:` section", "add roll: {kxx_m, zeta}");
  const engine::LoadCase& lc = ship.loadcase(loadcase);
  const auto intact = engine::loading_summary(ship, lc);
  const double gm = intact.equilibrium.gm_m;
  double gm_a = 0.0;
  if (!damage.empty())
    gm_a = engine::damage_stability(ship, lc, ship.damage_case(damage)).equilibrium.gm_m - gm;
  const dyn::ShipMathieu sm = dyn::mathieu_from_ship(intact.displacement_t, gm, gm_a, *ship.roll, omega,
                                                     ship.environment.gravity_m_per_s2);
  const dyn::FloquetResult f = dyn::floquet(sm.params);
  json doc{
      {"loadcase", lc.name},          {"damage", damage},         {"gm_m", gm},
      {"gm_amplitude_m", gm_a},       {"omega_rad_s", omega},     {"omega_m_rad_s", sm.omega_m_rad_s},
      {"alpha", sm.params.alpha},     {"gamma", sm.params.gamma}, {"mu", sm.params.mu},
      {"max_modulus", f.max_modulus}, {"stable", f.stable()},     {"verdict", dyn::to_string(f.verdict)}};
  if (out.json) {
    std::cout << doc.dump(2) << "\n";
  } else {
    fmt::print("{} — {}{}: GM {:.4f} m, GM_a {:.4f} m, ω_m {:.4f} rad/s at ω {:.4f} rad/s\n", ship.info.name,
               lc.name, damage.empty() ? "" : " with " + damage, gm, gm_a, sm.omega_m_rad_s, omega);
    fmt::print("α = {:.6f}, γ = {:.6f}, μ = {:.6f}: max |ρ| = {:.9f}, {}\n", sm.params.alpha, sm.params.gamma,
               sm.params.mu, f.max_modulus, dyn::to_string(f.verdict));
  }
  return kExitOk;
}

int run_kn(const std::string& ship_path, const std::string& displacements, const std::string& heels,
           double lcg, bool lcg_given, const OutputFlags& out) {
  const engine::Ship ship = engine::load_ship(ship_path);
  print_warnings(ship);
  const auto ds = engine::parse_range(displacements, "--displacements");
  const auto hs = engine::parse_range(heels, "--heel");
  std::vector<double> heels_rad;
  for (double h : hs) heels_rad.push_back(h * floodline::engine::kRadPerDeg);
  json doc, arr = json::array();
  if (!out.json) std::cout << "displacement_t,heel_deg,kn_m,draft_m,trim_m\n";
  for (double d : ds) {
    if (!(d > 0)) throw InputError("--displacements", "must be positive", "give tonnes > 0");
    // Free trim about the centre of buoyancy of the level ship at this displacement unless --lcg is given.
    double x = lcg;
    if (!lcg_given) {
      const hull::Equilibrium level = hull::solve_equilibrium(
          ship.hull, {d, Eigen::Vector3d(ship.hull.particulars().x_reference_m, 0, 0)}, ship.environment);
      x = level.centre_of_buoyancy_m[0];
    }
    const auto pts = hull::kn_curve(ship.hull, d, x, heels_rad, ship.environment);
    json row;
    row["displacement_t"] = d;
    row["lcg_m"] = x;
    json kn = json::array();
    for (const auto& p : pts) {
      kn.push_back(
          {{"heel_deg", p.heel_rad * kDegPerRad}, {"kn_m", p.gz_m}, {"status", hull::to_string(p.status)}});
      if (!out.json)
        std::cout << fmt::format("{:.6g},{:.6g},{:.10g},{},{}\n", d, p.heel_rad * kDegPerRad,
                                 shown(p.gz_m, 10),
                                 p.waterplane_defined ? fmt::format("{:.8g}", p.waterplane.draft_m) : "",
                                 p.waterplane_defined ? fmt::format("{:.8g}", p.waterplane.trim_m) : "");
    }
    row["kn"] = kn;
    arr.push_back(row);
  }
  if (out.json) {
    doc["ship"] = ship.info.name;
    doc["cross_curves"] = arr;
    std::cout << doc.dump(2) << "\n";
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

  std::string method = "lost-buoyancy", draught = "ds", tanks = "lose";
  auto flooding_flags = [&](CLI::App* cmd) {
    cmd->add_option("--method", method, "lost-buoyancy (SOLAS) or added-weight")->capture_default_str();
    cmd->add_option("--draught", draught, "ds, dp or dl: which SOLAS permeabilities")->capture_default_str();
    cmd->add_option("--tanks", tanks, "a breached tank's liquid: lose (it floods) or keep")
        ->capture_default_str();
  };

  auto* gz = app.add_subcommand("gz", "equilibrium and GZ curve (free trim, constant displacement)");
  std::string loadcase, heels = "0:5:60", damage;
  gz->add_option("ship", ship_path, "ship file (YAML)")->required();
  gz->add_option("--loadcase", loadcase, "load case name")->required();
  gz->add_option("--heel", heels, "heels A:STEP:B, degrees (with --damage: from θe, 0:STEP:EXTENT)")
      ->capture_default_str();
  gz->add_option("--damage", damage, "damage case: GZ of the flooded ship from its equilibrium");
  flooding_flags(gz);
  gz->add_flag("--json", out.json, "one JSON document on stdout");
  gz->add_flag("--csv", out.csv, "CSV on stdout");

  auto* kn = app.add_subcommand(
      "kn", "KN cross curves (free trim, G on the baseline) per displacement, CSV or --json");
  std::string kn_displacements, kn_heels = "0:10:90";
  double kn_lcg = 0.0;
  kn->add_option("ship", ship_path, "ship file (YAML)")->required();
  kn->add_option("--displacements", kn_displacements, "displacements A:STEP:B, t")->required();
  kn->add_option("--heel", kn_heels, "heels A:STEP:B, degrees")->capture_default_str();
  auto* kn_lcg_opt = kn->add_option("--lcg", kn_lcg, "LCG for the free trim, m (default: the level LCB)");
  kn->add_flag("--json", out.json, "one JSON document on stdout");

  auto* lcmd = app.add_subcommand("loadcase", "the intact condition of a load case: masses, tanks, GM");
  lcmd->add_option("ship", ship_path, "ship file (YAML)")->required();
  lcmd->add_option("--loadcase", loadcase, "load case name")->required();
  lcmd->add_flag("--json", out.json, "one JSON document on stdout");

  auto* dmg = app.add_subcommand("damage", "flooded equilibrium and GZ per damage case");
  std::string case_name;
  bool all = false;
  dmg->add_option("ship", ship_path, "ship file (YAML)")->required();
  dmg->add_option("--loadcase", loadcase, "load case name")->required();
  dmg->add_option("--case", case_name, "damage case name");
  dmg->add_flag("--all", all, "every damage case of the ship file");
  flooding_flags(dmg);
  dmg->add_flag("--json", out.json, "one JSON document on stdout");
  dmg->add_flag("--csv", out.csv, "CSV on stdout");

  auto* flood_cmd = app.add_subcommand(
      "flood",
      "a damage case flooded in time through the flood openings: levels, flows, floating position, stages");
  compartments::ProgressiveFloodingOptions fl_opt;
  double fl_breach = 0.0;
  std::string fl_draught = "ds";
  flood_cmd->add_option("ship", ship_path, "ship file (YAML)")->required();
  flood_cmd->add_option("--loadcase", loadcase, "load case name")->required();
  flood_cmd->add_option("--case", case_name, "damage case name")->required();
  flood_cmd
      ->add_option("--time", fl_opt.duration_s, "duration, s (the run stops earlier once the flows die out)")
      ->capture_default_str();
  flood_cmd->add_option("--dt", fl_opt.dt_s, "time step, s (backward Euler)")->capture_default_str();
  flood_cmd
      ->add_option(
          "--breach-area", fl_breach,
          "m² per breached room: flood through a hole in the shell (0: at once, the SOLAS assumption)")
      ->capture_default_str();
  flood_cmd->add_option("--draught", fl_draught, "ds, dp or dl: which SOLAS permeabilities")
      ->capture_default_str();
  flood_cmd->add_option("--record-every", fl_opt.record_every, "keep every n-th step in the history")
      ->capture_default_str();
  flood_cmd->add_flag("--air", fl_opt.air_compressibility,
                      "trapped air: compartments with air_vented: false resist the inflow (Boyle)");
  flood_cmd->add_flag("--json", out.json, "one JSON document on stdout");
  flood_cmd->add_flag("--csv", out.csv, "the time history as CSV on stdout");

  auto* cases_cmd =
      app.add_subcommand("cases", "the damage cases SOLAS II-1/7-1 generates from the zones, with p and r");
  cases_cmd->add_option("ship", ship_path, "ship file (YAML)")->required();
  cases_cmd->add_flag("--json", out.json, "one JSON document on stdout");

  auto* index_cmd = app.add_subcommand("index", "attained subdivision index A against the required R");
  std::string edition;
  int threads = 0;
  index_cmd->add_option("ship", ship_path, "ship file (YAML)")->required();
  index_cmd->add_option("--edition", edition, "2009 (default, or the ship file's) or 2020");
  index_cmd->add_option("--threads", threads,
                        "worker threads (0 = every core); the result does not depend on it");
  index_cmd->add_flag("--json", out.json, "one JSON document on stdout");
  index_cmd->add_flag("--csv", out.csv, "per-case CSV on stdout");

  auto* gmt = app.add_subcommand("gm-table", "GM of every load case intact and after every damage case");
  std::string gmt_which = "lost_buoyancy";
  gmt->add_option("ship", ship_path, "ship file (YAML)")->required();
  gmt->add_option("--gm", gmt_which, "which damaged GM: lost_buoyancy, intact_displacement, added_weight")
      ->capture_default_str();
  gmt->add_flag("--json", out.json, "one JSON document on stdout");
  gmt->add_flag("--csv", out.csv, "CSV shaped like the study's Table 5 on stdout");

  auto* cal = app.add_subcommand(
      "calibrate",
      "fit compartment bounds and tank fills to target GMs (bounded least squares, NLopt BOBYQA)");
  std::string plan_path, cal_output;
  bool cal_evaluate = false;
  cal->add_option("ship", ship_path, "ship file (YAML)")->required();
  cal->add_option("plan", plan_path, "calibration plan (YAML, docs/calibration.md)")->required();
  cal->add_option("-o,--output", cal_output, "write the fitted parameters and residuals (JSON) here");
  cal->add_flag("--evaluate", cal_evaluate, "only compute the targets on the ship as it is");
  cal->add_flag("--json", out.json, "one JSON document on stdout");

  auto* rep = app.add_subcommand("report", "self-contained HTML report with SVG figures and CSV/JSON data");
  std::string rep_dir, rep_lc, rep_gm = "lost_buoyancy";
  bool rep_no_index = false;
  double rep_omega = 0.0, rep_alpha = 0.0;
  rep->add_option("ship", ship_path, "ship file (YAML)")->required();
  rep->add_option("-o,--output", rep_dir, "folder to write report.html, report.json, figures/, data/")
      ->required();
  rep->add_option("--damage-loadcase", rep_lc,
                  "load case of the damage curves and the roll model (default: ds)");
  rep->add_flag("--no-index", rep_no_index, "skip the SOLAS index");
  rep->add_option("--omega", rep_omega,
                  "encounter frequency, rad/s (default: twice the natural roll frequency)");
  rep->add_option("--alpha", rep_alpha, "α for the γ radial plot (default: (ω_m/ω)² per load case)");
  rep->add_option("--gm", rep_gm, "damaged GM for γ: lost_buoyancy, intact_displacement, added_weight")
      ->capture_default_str();
  rep->add_flag("--json", out.json, "one JSON document on stdout");

  auto* roll = app.add_subcommand("roll", "roll dynamics: parametric roll (Floquet), γ from damage");
  roll->require_subcommand(1);
  dyn::MathieuParameters mp;
  int steps = 256, chart_steps = 32;
  auto* fl = roll->add_subcommand("floquet", "multipliers of φ'' + μφ' + (α + γ cos τ)φ = 0");
  fl->add_option("--alpha", mp.alpha, "α = (ω_m/ω)²")->required();
  fl->add_option("--gamma", mp.gamma, "γ = α·GM_a/GM_m")->required();
  fl->add_option("--mu", mp.mu, "μ = 2ζω_m/ω (>= 0)")->capture_default_str();
  fl->add_option("--steps", steps, "RKF78 steps per period")->capture_default_str();
  fl->add_flag("--json", out.json, "one JSON document on stdout");
  auto* chart =
      roll->add_subcommand("chart", "Ince–Strutt chart: max |ρ| over an α × γ grid (CSV, or --json)");
  std::string chart_alpha = "0:0.01:2", chart_gamma = "0:0.01:2";
  chart->add_option("--alpha", chart_alpha, "α grid A:STEP:B")->capture_default_str();
  chart->add_option("--gamma", chart_gamma, "γ grid A:STEP:B")->capture_default_str();
  chart->add_option("--mu", mp.mu, "damping μ")->capture_default_str();
  chart->add_option("--steps", chart_steps, "RKF78 steps per period")->capture_default_str();
  chart->add_option("--threads", threads, "worker threads (0 = every core)");
  bool ship_terms = false;
  double chart_zeta = 0.0;
  chart->add_flag("--ship-terms", ship_terms,
                  "axes in ship terms: --alpha gives ω/ω_m, --gamma GM_a/GM_m, damping from --zeta");
  chart->add_option("--zeta", chart_zeta, "roll damping ratio ζ (ship terms)");
  chart->add_flag("--json", out.json, "one JSON document on stdout");
  auto* gam =
      roll->add_subcommand("gamma", "γ = α·|GM_intact − GM_damaged|/GM_intact per load and damage case");
  std::string gm_table;
  double gamma_alpha = 0.0;
  gam->add_option("ship", ship_path, "ship file (YAML): GMs from the damage engine");
  gam->add_option("--gm-table", gm_table, "CSV shaped like the study's Table 5 instead of a ship");
  gam->add_option("--alpha", gamma_alpha, "α of the excitation")->required();
  std::string gm_which = "lost_buoyancy";
  gam->add_option("--gm", gm_which,
                  "with a ship: which damaged GM (lost_buoyancy, intact_displacement, added_weight)")
      ->capture_default_str();
  gam->add_flag("--json", out.json, "one JSON document on stdout");

  ModelFlags mf;
  double sim_periods = 20;
  int samples = 50, transient = 100, count = 64, lyap_periods = 10000, basin_periods = 16, basin_steps = 100;
  std::string forcing_range = "0:0.01:0.3", basin_phi = "-1:0.02:1", basin_rate = "-1:0.02:1",
              omega_range = "0.5:0.05:1.5";
  double p_max = 1.0;
  auto* sim = roll->add_subcommand("simulate", "time history and phase portrait (adaptive Dormand–Prince)");
  add_model_flags(sim, mf);
  sim->add_option("--periods", sim_periods, "excitation periods")->capture_default_str();
  sim->add_option("--samples", samples, "samples per period")->capture_default_str();
  sim->add_flag("--json", out.json, "one JSON document on stdout");
  auto* poin = roll->add_subcommand("poincare", "stroboscopic Poincaré map and period detection");
  add_model_flags(poin, mf);
  poin->add_option("--transient", transient, "periods discarded first")->capture_default_str();
  poin->add_option("--count", count, "Poincaré points")->capture_default_str();
  poin->add_flag("--json", out.json, "one JSON document on stdout");
  auto* bif = roll->add_subcommand("bifurcation", "bifurcation diagram over the excitation amplitude");
  add_model_flags(bif, mf);
  bif->add_option("--forcing-range", forcing_range, "P values A:STEP:B")->capture_default_str();
  bif->add_option("--transient", transient, "periods discarded first")->capture_default_str();
  bif->add_option("--count", count, "Poincaré points per P")->capture_default_str();
  bif->add_flag("--json", out.json, "one JSON document on stdout");
  auto* lyap =
      roll->add_subcommand("lyapunov", "largest Lyapunov exponent (Benettin), with the λ1 + λ2 = −β check");
  add_model_flags(lyap, mf);
  lyap->add_option("--transient", transient, "periods discarded first")->capture_default_str();
  lyap->add_option("--periods", lyap_periods, "periods averaged")->capture_default_str();
  lyap->add_flag("--json", out.json, "one JSON document on stdout");
  auto* basin =
      roll->add_subcommand("basin", "safe basin: initial conditions that do not capsize within N periods");
  add_model_flags(basin, mf);
  basin->add_option("--phi", basin_phi, "initial roll angles A:STEP:B, rad")->capture_default_str();
  basin->add_option("--rate", basin_rate, "initial roll rates A:STEP:B, rad/s")->capture_default_str();
  basin->add_option("--periods", basin_periods, "periods")->capture_default_str();
  basin->add_option("--steps", basin_steps, "RK4 steps per period")->capture_default_str();
  basin->add_option("--threads", threads, "worker threads (0 = every core)");
  basin->add_flag("--json", out.json, "one JSON document on stdout");
  auto* integ = roll->add_subcommand(
      "integrity", "integrity curve: safe-basin area against P, with the Melnikov threshold");
  add_model_flags(integ, mf);
  integ->add_option("--forcing-range", forcing_range, "P values A:STEP:B")->capture_default_str();
  integ->add_option("--phi", basin_phi, "initial roll angles A:STEP:B, rad")->capture_default_str();
  integ->add_option("--rate", basin_rate, "initial roll rates A:STEP:B, rad/s")->capture_default_str();
  integ->add_option("--periods", basin_periods, "periods")->capture_default_str();
  integ->add_option("--threads", threads, "worker threads (0 = every core)");
  integ->add_flag("--json", out.json, "one JSON document on stdout");
  auto* bound =
      roll->add_subcommand("boundary", "capsize boundary in the (ω, P) plane, from upright at rest");
  add_model_flags(bound, mf);
  bound->add_option("--omega-range", omega_range, "ω values A:STEP:B")->capture_default_str();
  bound->add_option("--p-max", p_max, "largest P searched")->capture_default_str();
  bound->add_option("--periods", basin_periods, "periods")->capture_default_str();
  bound->add_flag("--json", out.json, "one JSON document on stdout");

  auto* mat =
      roll->add_subcommand("mathieu", "α, γ, μ of a load case (and damage case) at an encounter frequency");
  double mat_omega = 0.0;
  mat->add_option("ship", ship_path, "ship file (YAML) with a roll: section")->required();
  mat->add_option("--loadcase", loadcase, "load case")->required();
  mat->add_option("--damage", damage, "damage case: GM_a = GM_damaged − GM_intact (the study's δGM)");
  mat->add_option("--omega", mat_omega, "encounter frequency, rad/s")->required();
  mat->add_flag("--json", out.json, "one JSON document on stdout");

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
    if (gz->parsed())
      return run_gz(ship_path, loadcase, heels, damage, flooding_options(method, draught, tanks), out);
    if (lcmd->parsed()) return run_loadcase(ship_path, loadcase, out);
    if (kn->parsed())
      return run_kn(ship_path, kn_displacements, kn_heels, kn_lcg, kn_lcg_opt->count() > 0, out);
    if (cases_cmd->parsed()) return run_cases(ship_path, out);
    if (fl->parsed()) return run_floquet(mp, steps, out);
    if (chart->parsed())
      return run_chart(chart_alpha, chart_gamma, mp.mu, chart_steps, threads, ship_terms, chart_zeta, out);
    if (gam->parsed()) return run_gamma(ship_path, gm_table, gamma_alpha, gm_which, out);
    if (mat->parsed()) return run_mathieu(ship_path, loadcase, damage, mat_omega, out);
    if (sim->parsed()) return run_simulate(mf, sim_periods, samples, out);
    if (poin->parsed()) return run_poincare(mf, transient, count, out);
    if (bif->parsed()) return run_bifurcation(mf, forcing_range, transient, count, out);
    if (lyap->parsed()) return run_lyapunov(mf, transient, lyap_periods, out);
    if (basin->parsed())
      return run_basin(mf, basin_grid(basin_phi, basin_rate, basin_periods, basin_steps, threads), out);
    if (integ->parsed())
      return run_integrity(mf, basin_grid(basin_phi, basin_rate, basin_periods, 100, threads), forcing_range,
                           out);
    if (bound->parsed()) return run_boundary(mf, omega_range, p_max, basin_periods, out);
    if (index_cmd->parsed()) return run_index(ship_path, edition, threads, out);
    if (gmt->parsed()) return run_gm_table(ship_path, gmt_which, out);
    if (rep->parsed())
      return run_report(ship_path, rep_dir, rep_lc, rep_no_index, rep_omega, rep_alpha, rep_gm, out);
    if (cal->parsed()) return run_calibrate(ship_path, plan_path, cal_output, cal_evaluate, out);
    if (flood_cmd->parsed()) {
      fl_opt.flooding = flooding_options("lost-buoyancy", fl_draught, "lose");
      return run_flood(ship_path, loadcase, case_name, fl_opt, fl_breach, out);
    }
    if (dmg->parsed())
      return run_damage(ship_path, loadcase, case_name, all, flooding_options(method, draught, tanks), out);
  } catch (const InputError& e) {
    std::cerr << "floodline: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "floodline: internal error: " << e.what() << "\n";
    return 1;
  }
  return kExitOk;
}
