#include "floodline/io/json.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "floodline/base/constants.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/engine/inventory.hpp"

namespace floodline::io {

void add_ship_notes(Json& doc, const engine::Ship& ship, const std::vector<std::string>& more_warnings) {
  Json warnings = Json::array();
  for (const auto& w : ship.warnings) warnings.push_back(w);
  for (const auto& w : more_warnings) warnings.push_back(w);
  doc["warnings"] = warnings;
  Json repairs = Json::array();
  for (const auto& rec : ship.mesh_repairs) {
    const auto& r = rec.repair;
    repairs.push_back({{"file", rec.file},
                       {"triangles_before", rec.triangles_before},
                       {"triangles_after", rec.triangles_after},
                       {"vertices_welded", r.vertices_welded},
                       {"degenerate_triangles_removed", r.degenerate_triangles_removed},
                       {"duplicate_triangles_removed", r.duplicate_triangles_removed},
                       {"vertices_split", r.vertices_split},
                       {"edges_stitched", r.edges_stitched},
                       {"components_united", r.components_united},
                       {"self_intersections_before", r.self_intersections_before},
                       {"self_intersections_after", r.self_intersections_after},
                       {"volume_before_m3", r.volume_before_m3},
                       {"volume_after_m3", r.volume_after_m3},
                       {"changes", r.changes}});
  }
  doc["mesh_repair"] = repairs;
}

Json to_json(const hull::Hydrostatics& h, std::optional<double> mct_with_kg) {
  Json j;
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
  j["lwl_m"] = h.lwl_m;
  j["bwl_m"] = h.bwl_m;
  j["cb"] = h.cb;
  j["cp"] = h.cp;
  j["cm"] = h.cm;
  j["cwp"] = h.cwp;
  j["coefficients_basis"] = {{"length", h.basis_is_lpp ? "Lpp" : "Lwl"},
                             {"length_m", h.basis_length_m},
                             {"breadth", "Bwl"},
                             {"breadth_m", h.basis_breadth_m},
                             {"draft", "draft_m (at x_reference_m)"}};
  j["wetted_area_m2"] = h.wetted_area_m2;
  j["midship_area_m2"] = h.midship_area_m2;
  return j;
}

Json to_json(const hull::Equilibrium& e) {
  Json j;
  j["status"] = hull::to_string(e.status);
  if (!e.message.empty()) j["message"] = e.message;
  // On its side or on end (or trimmed past it) a waterplane has no draft or trim: null there.
  auto plane = [&](double v) { return e.waterplane_defined ? Json(v) : Json(nullptr); };
  j["draft_m"] = plane(e.waterplane.draft_m);
  j["draft_aft_m"] = plane(e.draft_aft_m);
  j["draft_fwd_m"] = plane(e.draft_fwd_m);
  j["heel_deg"] = e.attitude.heel_rad * kDegPerRad;
  j["trim_m"] = plane(e.waterplane.trim_m);
  j["gm_m"] = e.gm_m;
  j["gml_m"] = e.gml_m;
  j["lcb_m"] = e.centre_of_buoyancy_m[0];
  j["tcb_m"] = e.centre_of_buoyancy_m[1];
  j["kb_m"] = e.centre_of_buoyancy_m[2];
  return j;
}

Json gz_points_json(const std::vector<hull::GzPoint>& points, double sign) {
  Json pts = Json::array();
  for (const auto& p : points) {
    Json j;
    j["heel_deg"] = p.heel_rad * kDegPerRad;
    j["status"] = hull::to_string(p.status);
    j["gz_m"] = sign * p.gz_m;
    j["draft_m"] = p.waterplane_defined ? Json(p.waterplane.draft_m) : Json(nullptr);
    j["trim_m"] = p.waterplane_defined ? Json(p.waterplane.trim_m) : Json(nullptr);
    j["keel_draft_m"] = p.status == hull::EquilibriumStatus::converged && std::isfinite(p.keel_draft_m)
                            ? Json(p.keel_draft_m)
                            : Json(nullptr);
    pts.push_back(j);
  }
  return pts;
}

Json to_json(const compartments::DamageResult& r) {
  const auto& e = r.equilibrium;
  Json j;
  j["name"] = r.name;
  j["compartments"] = r.compartments;
  j["status"] = compartments::to_string(r.status);
  if (!r.message.empty()) j["message"] = r.message;
  j["method"] = r.method == compartments::FloodingMethod::lost_buoyancy ? "lost_buoyancy" : "added_weight";
  // The keys are always there; the figures are null where the status has none: no floating position (sinks,
  // no equilibrium) leaves no draft, heel, trim or GM, and without a stable one (capsizes too) there is no
  // GZmax, θv or range. They used to be the placeholders or the heel where a failed iteration stopped.
  const bool floats = compartments::has_floating_position(r);
  const bool gz = compartments::has_gz_figures(r.status);
  auto floating = [&](double v) { return floats ? Json(v) : Json(nullptr); };
  auto stable = [&](double v) { return gz ? Json(v) : Json(nullptr); };
  // A ship standing on end (or trimmed past it) floats, but its waterplane has no draft or trim.
  auto plane = [&](double v) { return floats && e.waterplane_defined ? Json(v) : Json(nullptr); };
  j["draft_m"] = plane(e.waterplane.draft_m);
  j["draft_aft_m"] = plane(e.draft_aft_m);
  j["draft_fwd_m"] = plane(e.draft_fwd_m);
  j["heel_deg"] = floating(e.attitude.heel_rad * kDegPerRad);
  j["trim_m"] = plane(e.waterplane.trim_m);
  j["gm_m"] = floating(r.method == compartments::FloodingMethod::added_weight ? r.gm_added_weight_m : e.gm_m);
  j["gm_lost_buoyancy_m"] = floating(e.gm_m);
  j["gm_added_weight_m"] = floating(r.gm_added_weight_m);
  j["gm_intact_displacement_m"] = floating(r.gm_intact_displacement_m);
  j["flood_water_t"] = floating(r.flood_water_t);
  j["gz_max_m"] = stable(r.gz_max_m);
  j["heel_at_gz_max_deg"] = stable(r.heel_at_gz_max_rad * kDegPerRad);
  j["theta_v_deg"] = stable(r.theta_v_rad * kDegPerRad);
  j["theta_v_by"] = !gz ? Json(nullptr)
                        : Json(r.theta_v_by_opening ? "opening " + r.theta_v_opening
                                                    : (r.vanishing_found ? "gz" : "end of computed range"));
  j["range_deg"] = stable(r.range_rad * kDegPerRad);
  j["deck_freeboard_m"] = floats && r.deck_edge.least_m ? Json(*r.deck_edge.least_m) : Json(nullptr);
  j["deck_immersed_x_m"] =
      floats && r.deck_edge.immersed_x_m ? Json(*r.deck_edge.immersed_x_m) : Json(nullptr);
  Json ops = Json::array();
  for (const auto& o : r.openings) {
    Json oj;
    oj["name"] = o.name;
    oj["kind"] = compartments::to_string(o.kind);
    oj["height_above_waterline_m"] = o.height_above_waterline_m;
    oj["immersed"] = o.immersed;
    oj["immersion_heel_deg"] = o.immerses_in_range ? Json(o.immersion_heel_rad * kDegPerRad) : Json(nullptr);
    ops.push_back(oj);
  }
  j["openings"] = ops;
  j["gz"] = gz_points_json(r.gz, r.heel_direction);
  return j;
}

Json case_json(const engine::Ship& ship, const regulations::GeneratedCase& g) {
  Json j;
  j["zones"] = {g.first_zone, g.last_zone};
  j["side"] = regulations::to_string(g.side);
  j["barrier"] = g.barrier;
  j["b_m"] = g.b_m;
  Json names = Json::array();
  for (std::size_t i : g.compartments) names.push_back(ship.compartments[i].name);
  j["compartments"] = names;
  j["p"] = g.p;
  j["r"] = g.r;
  return j;
}

const char* draught_name(compartments::Draught d) {
  return d == compartments::Draught::ds ? "ds" : d == compartments::Draught::dp ? "dp" : "dl";
}

std::string zone_text(const regulations::GeneratedCase& g) {
  return g.first_zone == g.last_zone ? std::to_string(g.first_zone)
                                     : std::to_string(g.first_zone) + "-" + std::to_string(g.last_zone);
}

std::string names_text(const engine::Ship& ship, const std::vector<std::size_t>& idx) {
  std::string s;
  for (std::size_t i : idx) s += (s.empty() ? "" : ",") + ship.compartments[i].name;
  return s.empty() ? "-" : s;
}

std::string hydrostatics_csv(const std::vector<hull::Hydrostatics>& table,
                             const std::vector<std::optional<double>>& mct_with_kg) {
  std::string csv;
  bool header = true;
  for (std::size_t k = 0; k < table.size(); ++k) {
    // One column per value; the basis object flattens to coefficients_basis_length, ..._length_m, ...
    const Json row = to_json(table[k], mct_with_kg[k]);
    Json j = Json::object();
    for (auto it = row.begin(); it != row.end(); ++it) {
      if (!it->is_object()) {
        j[it.key()] = *it;
        continue;
      }
      for (auto sub = it->begin(); sub != it->end(); ++sub) j[it.key() + "_" + sub.key()] = *sub;
    }
    if (header) {
      std::string line;
      for (auto it = j.begin(); it != j.end(); ++it) line += (line.empty() ? "" : ",") + it.key();
      csv += line + "\n";
      header = false;
    }
    std::string line;
    for (auto it = j.begin(); it != j.end(); ++it) {
      line += line.empty() ? "" : ",";
      line += it->is_string() ? it->get<std::string>() : fmt::format("{:.10g}", it->get<double>());
    }
    csv += line + "\n";
  }
  return csv;
}

std::string gz_points_csv(const std::vector<hull::GzPoint>& points, double sign) {
  std::string csv = "heel_deg,gz_m,draft_m,trim_m,status,keel_draft_m\n";
  for (const auto& p : points)
    csv += fmt::format("{:.10g},{:.10g},{},{},{},{}\n", p.heel_rad * kDegPerRad, sign * p.gz_m,
                       p.waterplane_defined ? fmt::format("{:.10g}", p.waterplane.draft_m) : "",
                       p.waterplane_defined ? fmt::format("{:.10g}", p.waterplane.trim_m) : "",
                       hull::to_string(p.status),
                       p.status == hull::EquilibriumStatus::converged && std::isfinite(p.keel_draft_m)
                           ? fmt::format("{:.10g}", p.keel_draft_m)
                           : "");
  return csv;
}

std::string damage_csv(const std::vector<compartments::DamageResult>& results) {
  std::string csv =
      "name,compartments,status,draft_m,heel_deg,trim_m,gm_m,gz_max_m,theta_v_deg,range_deg,"
      "deck_freeboard_m\n";
  for (const auto& r : results) {
    std::string names;
    for (const auto& c : r.compartments) names += (names.empty() ? "" : ";") + c;
    // Empty fields where the status has no such figure (as in to_json above).
    const bool floats = compartments::has_floating_position(r), gz = compartments::has_gz_figures(r.status);
    const bool plane = floats && r.equilibrium.waterplane_defined;
    auto field = [](bool has, double v) { return has ? fmt::format("{:.10g}", v) : std::string(); };
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", r.name, names, compartments::to_string(r.status),
                       field(plane, r.equilibrium.waterplane.draft_m),
                       field(floats, r.equilibrium.attitude.heel_rad * kDegPerRad),
                       field(plane, r.equilibrium.waterplane.trim_m), field(floats, r.equilibrium.gm_m),
                       field(gz, r.gz_max_m), field(gz, r.theta_v_rad * kDegPerRad),
                       field(gz, r.range_rad * kDegPerRad),
                       field(floats && r.deck_edge.least_m, r.deck_edge.least_m.value_or(0.0)));
  }
  return csv;
}

std::optional<std::string> deck_immersed_note(const compartments::DamageResult& r) {
  // Said where s takes the GZ curve's figures; a capsize's s is 0 whatever the deck does.
  if (!compartments::has_floating_position(r) || !compartments::has_gz_figures(r.status) ||
      !r.deck_edge.immersed_x_m)
    return std::nullopt;
  return fmt::format(
      "the deck edge is under water from x = {:.1f} to {:.1f} m, {:.2f} m deep at most: the hull counts as "
      "watertight up to its deck, so only the openings and immersion limits given there bound s (SOLAS "
      "II-1/7-2.5.2, 7-2.5.3)",
      (*r.deck_edge.immersed_x_m)[0], (*r.deck_edge.immersed_x_m)[1], -r.deck_edge.least_m.value_or(0.0));
}

std::string case_verdict(const regulations::CaseResult& c) {
  if (c.s >= 1.0 - 1e-12) return "survives";
  if (c.status != compartments::DamageStatus::survives && c.levels.size() == 1)
    return compartments::to_string(c.status);
  std::vector<std::string> why;
  for (const auto& l : c.levels)
    if (l.s_min < 1.0 && !l.s_reason.empty() && std::find(why.begin(), why.end(), l.s_reason) == why.end())
      why.push_back(l.s_reason);
  std::string text = c.s <= 0.0 ? "s = 0" : "s < 1";
  for (std::size_t i = 0; i < why.size(); ++i) text += (i ? "; " : ": ") + why[i];
  return text;
}

Json index_json(const engine::Ship& ship, const regulations::IndexResult& r, const std::string& edition) {
  Json doc;
  doc["ship"] = ship.info.name;
  doc["edition"] = edition;
  if (r.status != regulations::IndexStatus::computed) doc["status"] = regulations::to_string(r.status);
  doc["required_index"] = r.required_index;
  doc["attained_index"] = r.attained_index;
  doc["passes"] = r.passes;
  if (!r.reason.empty()) doc["reason"] = r.reason;
  Json partial;
  for (const auto& p : r.partial)
    partial[draught_name(p.draught)] = {
        {"loadcase", p.loadcase}, {"draft_m", p.draft_m}, {"index", p.index}, {"floor", p.floor}};
  doc["partial"] = partial;
  Json arr = Json::array();
  for (const auto& c : r.results) {
    const regulations::GeneratedCase& g = r.cases[c.case_index];
    Json j = case_json(ship, g);
    j["draught"] = draught_name(c.draught);
    j["v"] = c.v;
    j["s"] = c.s;
    j["contribution"] = c.contribution;
    j["status"] = compartments::to_string(c.status);
    j["verdict"] = case_verdict(c);
    // No floating position, no θe, GZmax or range (null, like the text table's "-").
    const bool floats = compartments::has_gz_figures(c.status);
    j["theta_e_deg"] = floats ? Json(c.theta_e_deg) : Json(nullptr);
    j["gz_max_m"] = floats ? Json(c.gz_max_m) : Json(nullptr);
    j["range_deg"] = floats ? Json(c.range_deg) : Json(nullptr);
    j["gz_stopped_at_targets"] = c.gz_stopped_at_targets;
    j["deck_freeboard_m"] = floats && c.deck_freeboard_m ? Json(*c.deck_freeboard_m) : Json(nullptr);
    j["s_intermediate"] = c.s_intermediate;
    j["equalisation_time_s"] = c.equalisation_time_s ? Json(*c.equalisation_time_s) : Json(nullptr);
    Json final_names = Json::array();
    for (std::size_t i : c.final_set) final_names.push_back(ship.compartments[i].name);
    j["final_compartments"] = final_names;
    Json levels = Json::array();
    for (const auto& l : c.levels) {
      Json names = Json::array();
      for (std::size_t i : l.governing) names.push_back(ship.compartments[i].name);
      levels.push_back(
          {{"h_m", l.h_m}, {"v", l.v}, {"s_min", l.s_min}, {"governing", names}, {"s_reason", l.s_reason}});
    }
    j["levels"] = levels;
    arr.push_back(j);
  }
  doc["cases"] = arr;
  doc["flooding_calculations"] = r.evaluations;
  return doc;
}

std::string index_csv(const engine::Ship& ship, const regulations::IndexResult& r) {
  std::string csv =
      "draught,zones,side,barrier,b_m,compartments,p,r,v,s,contribution,status,theta_e_deg,gz_max_m,range_"
      "deg,levels,verdict,gz_stopped_at_targets,deck_freeboard_m\n";
  for (const auto& c : r.results) {
    const regulations::GeneratedCase& g = r.cases[c.case_index];
    std::string names = names_text(ship, g.compartments);
    std::replace(names.begin(), names.end(), ',', ';');
    const bool floats = compartments::has_gz_figures(c.status);  // else θe, GZmax and range are empty
    auto figure = [&](double x) { return floats ? fmt::format("{:.10g}", x) : std::string(); };
    csv += fmt::format(
        "{},{},{},{},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{},{},{},{},{},\"{}\",{},{}\n",
        draught_name(c.draught), zone_text(g), regulations::to_string(g.side), g.barrier, g.b_m, names, g.p,
        g.r, c.v, c.s, c.contribution, compartments::to_string(c.status), figure(c.theta_e_deg),
        figure(c.gz_max_m), figure(c.range_deg), c.levels.size(), case_verdict(c),
        c.gz_stopped_at_targets ? "true" : "false",  // GZmax and range are then lower bounds
        floats && c.deck_freeboard_m ? fmt::format("{:.10g}", *c.deck_freeboard_m) : std::string());
  }
  return csv;
}

std::optional<std::string> index_deck_note(const regulations::IndexResult& r) {
  std::size_t count = 0;
  const regulations::CaseResult* deepest = nullptr;
  for (const auto& c : r.results)
    if (c.s > 0.0 && compartments::has_gz_figures(c.status) && c.deck_freeboard_m &&
        *c.deck_freeboard_m < 0.0) {
      ++count;
      if (!deepest || *c.deck_freeboard_m < *deepest->deck_freeboard_m) deepest = &c;
    }
  if (!deepest) return std::nullopt;
  const regulations::GeneratedCase& g = r.cases[deepest->case_index];
  return fmt::format(
      "{} case{} with s > 0 {} the deck edge under water at the final equilibrium "
      "(deepest {:.2f} m: {} zones {} {} k {}). The hull counts as watertight up to its deck: "
      "only openings and immersion limits on the deck (subdivision.immersion_limits) would lower s there "
      "(SOLAS II-1/7-2.5.2, 7-2.5.3).",
      count, count == 1 ? "" : "s", count == 1 ? "has" : "have", -*deepest->deck_freeboard_m,
      draught_name(deepest->draught), zone_text(g), regulations::to_string(g.side), g.barrier);
}

std::pair<std::string, std::string> opening_sides(const engine::Ship& ship,
                                                  const compartments::ProgressiveFlooding& run,
                                                  const compartments::FloodOpening& o) {
  auto name = [&](int k) {
    return k < 0 ? std::string("sea") : ship.compartments[static_cast<std::size_t>(k)].name;
  };
  for (const auto& f : ship.flood_openings)
    if (f.name == o.name) return std::make_pair(name(f.from), name(f.to));
  // A breach: from the sea into a room of the network.
  return std::make_pair(std::string("sea"),
                        ship.compartments[run.network.rooms[static_cast<std::size_t>(o.to)]].name);
}

Json flood_json(const engine::Ship& ship, const std::string& loadcase, const compartments::DamageCase& dc,
                const compartments::ProgressiveFlooding& run, const regulations::IntermediateAssessment& a,
                double dt_s) {
  const auto& net = run.network;
  std::vector<std::string> rooms, open;
  for (std::size_t i : net.rooms) rooms.push_back(ship.compartments[i].name);
  for (std::size_t i : net.open_to_sea) open.push_back(ship.compartments[i].name);
  Json doc;
  doc["ship"] = ship.info.name;
  doc["loadcase"] = loadcase;
  doc["case"] = dc.name;
  doc["status"] = compartments::to_string(run.status);
  doc["message"] = run.message;
  doc["end_time_s"] = run.end_time_s;
  doc["dt_s"] = dt_s;
  Json nj;
  nj["rooms"] = rooms;
  nj["open_to_sea"] = open;
  Json oj = Json::array();
  for (const auto& o : net.openings) {
    const auto sides = opening_sides(ship, run, o);
    oj.push_back({{"name", o.name},
                  {"kind", compartments::to_string(o.kind)},
                  {"from", sides.first},
                  {"to", sides.second},
                  {"area_m2", o.area_m2},
                  {"discharge_coefficient", o.discharge_coefficient}});
  }
  nj["openings"] = oj;
  doc["network"] = nj;
  doc["equalisation_time_s"] = run.equalisation_time_s ? Json(*run.equalisation_time_s) : Json(nullptr);
  doc["s_intermediate"] = a.s_intermediate;
  doc["s_intermediate_reason"] = a.reason;
  Json ev = Json::array();
  for (const auto& e : run.history.events)
    ev.push_back({{"time_s", e.time_s}, {"opening", e.opening}, {"what", e.what}});
  doc["events"] = ev;
  Json hist = Json::array();
  for (const auto& st : run.history.states) {
    Json h;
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
  Json stages = Json::array();
  const bool limits = ship.subdivision && !ship.subdivision->data.immersion_limits.empty();
  for (std::size_t k = 0; k < run.stages.size(); ++k) {
    const auto& st = run.stages[k];
    Json sj;
    sj["label"] = st.label;
    sj["time_s"] = st.time_s;
    sj["water_m3"] = st.water_m3;
    sj["result"] = to_json(st.result);
    if (limits) sj["immersion_limits_under"] = engine::immersion_limits_under(ship, run, k);
    stages.push_back(sj);
  }
  doc["stages"] = stages;
  return doc;
}

std::string flood_csv(const engine::Ship& ship, const compartments::ProgressiveFlooding& run) {
  std::string csv = "time_s,draft_m,heel_deg,trim_m";
  for (std::size_t i : run.network.rooms) {
    const std::string& r = ship.compartments[i].name;
    csv += ",water_m3:" + r + ",level_m:" + r;
  }
  for (const auto& o : run.network.openings) csv += ",flow_m3_per_s:" + o.name;
  csv += "\n";
  for (const auto& st : run.history.states) {
    csv += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g}", st.time_s, st.waterplane.draft_m,
                       st.attitude.heel_rad * kDegPerRad, st.waterplane.trim_m);
    for (std::size_t i = 0; i < run.network.rooms.size(); ++i)
      csv += fmt::format(",{:.10g},{:.10g}", st.water_m3[i], st.level_m[i]);
    for (double q : st.flow_m3_per_s) csv += fmt::format(",{:.10g}", q);
    csv += "\n";
  }
  return csv;
}

namespace {
Json complex_json(const std::complex<double>& z) {
  return Json::array({z.real(), z.imag()});
}
}  // namespace

Json to_json(const dynamics::FloquetResult& r, const dynamics::MathieuParameters& p) {
  Json doc;
  doc["alpha"] = p.alpha;
  doc["gamma"] = p.gamma;
  doc["mu"] = p.mu;
  doc["multipliers"] = Json::array({complex_json(r.multipliers[0]), complex_json(r.multipliers[1])});
  doc["max_modulus"] = r.max_modulus;
  doc["growth_per_period"] = r.growth_per_period;
  doc["stable"] = r.stable();
  doc["verdict"] = dynamics::to_string(r.verdict);
  return doc;
}

Json loadcase_json(const engine::Ship& ship, const engine::LoadCase& lc,
                   const compartments::LoadingSummary& s) {
  Json l;
  l["name"] = lc.name;
  l["displacement_t"] = s.displacement_t;
  l["lcg_m"] = s.centre_of_gravity_m[0];
  l["tcg_m"] = s.centre_of_gravity_m[1];
  l["vcg_m"] = s.centre_of_gravity_m[2];
  l["free_surface_moment_tm"] = s.free_surface_moment_tm;
  Json items = Json::array();
  for (const auto& it : lc.condition.items)
    items.push_back({{"name", it.name},
                     {"mass_t", it.mass_t},
                     {"lcg_m", it.centre_m[0]},
                     {"tcg_m", it.centre_m[1]},
                     {"vcg_m", it.centre_m[2]}});
  l["items"] = items;
  Json tanks = Json::array();
  for (const auto& t : engine::tank_states(ship, lc))
    tanks.push_back({{"name", t.name},
                     {"volume_m3", t.volume_m3},
                     {"fill", t.fill},
                     {"density_t_per_m3", t.density_t_per_m3},
                     {"mass_t", t.mass_t},
                     {"lcg_m", t.centroid_m[0]},
                     {"tcg_m", t.centroid_m[1]},
                     {"vcg_m", t.centroid_m[2]},
                     {"free_surface_moment_tm", t.free_surface_moment_tm}});
  l["tanks"] = tanks;
  Json eq = to_json(s.equilibrium);
  eq["gm_solid_m"] = s.equilibrium.gm_solid_m;
  eq["deck_freeboard_m"] = s.deck_freeboard_m ? Json(*s.deck_freeboard_m) : Json(nullptr);
  return {{"loadcase", l}, {"equilibrium", eq}};
}

Json to_json(const regulations::IntactCriterion& c) {
  return {{"clause", c.clause}, {"description", c.description},
          {"value", c.value},   {"required", c.required},
          {"unit", c.unit},     {"passes", c.passes}};
}

Json to_json(const regulations::WeatherCriterion& w) {
  Json crit = Json::array();
  for (const auto& c : w.criteria) crit.push_back(to_json(c));
  return {{"status", regulations::to_string(w.status)},
          {"lw1_m", w.lw1_m},
          {"lw2_m", w.lw2_m},
          {"phi0_deg", w.phi0_deg},
          {"phi0_limit_deg", w.phi0_limit_deg},
          {"phi1_deg", w.phi1_deg},
          {"phi2_deg", w.phi2_deg},
          {"phi_c_deg", w.phi_c_deg},
          {"area_a_m_rad", w.area_a_m_rad},
          {"area_b_m_rad", w.area_b_m_rad},
          {"roll_period_s", w.roll_period_s},
          {"c", w.c},
          {"x1", w.x1},
          {"x2", w.x2},
          {"k", w.k},
          {"s", w.s},
          {"r", w.r},
          {"og_m", w.og_m},
          {"criteria", crit},
          {"warnings", w.warnings},
          {"passes", w.passes}};
}

Json to_json(const engine::IntactCriteria& c) {
  Json general = Json::array();
  for (const auto& k : c.general) general.push_back(to_json(k));
  Json doc{{"loadcase", c.loadcase},
           {"equilibrium", to_json(c.equilibrium)},
           {"downflooding_deg", c.downflooding_deg ? Json(*c.downflooding_deg) : Json(nullptr)},
           {"downflooding_opening", c.downflooding_opening},
           {"deck_edge_immersion_deg",
            c.deck_edge_immersion_deg ? Json(*c.deck_edge_immersion_deg) : Json(nullptr)},
           {"waterline_length_m", c.waterline_length_m},
           {"beam_m", c.beam_m},
           {"draft_m", c.draft_m},
           {"cb", c.cb},
           {"bilge_keel_area_m2", c.bilge_keel_area_m2},
           {"windage",
            {{"area_m2", c.windage.area_m2},
             {"centroid_z_m", c.windage.centroid_z_m},
             {"lever_m", c.windage.lever_m}}},
           {"general", general},
           {"weather", c.weather ? to_json(*c.weather) : Json(nullptr)}};
  if (!c.weather) doc["weather_absent"] = c.weather_absent;
  doc["passes"] = c.passes;
  return doc;
}

namespace {
Json optional_number(const std::optional<double>& v) {
  return v ? Json(*v) : Json(nullptr);
}
Json finite_or_null(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

Json check_json(const engine::SgiscCheck& c, bool parametric) {
  const auto& r = c.result;
  Json crests = Json::array();
  for (std::size_t k = 0; k < c.wave_crests.size(); ++k)
    crests.push_back({{"crest", c.wave_crests[k]}, {"gm_m", finite_or_null(c.wave_gm_m[k])}});
  Json doc{{"failure_mode", r.failure_mode},
           {"level", 1},
           {"clause", r.clause},
           {"method", regulations::to_string(r.method)},
           {"value", r.value},
           {"limit", r.limit},
           {"quantity", parametric ? "dGM1/GM" : "GM_min_m"},
           {"vulnerable", r.vulnerable},
           {"applies", r.applies ? Json(*r.applies) : Json(nullptr)},
           {"steepness", c.steepness},
           {"draught_low_m", c.draught_low_m},
           {"inertia_low_m4", c.inertia_low_m4}};
  if (parametric) {
    doc["draught_high_m"] = c.draught_high_m;
    doc["inertia_high_m4"] = c.inertia_high_m4;
  }
  doc["formula_value_m"] = c.formula_value_m;
  doc["wave"] = {{"length_m", c.wave_length_m},
                 {"height_m", c.wave_height_m},
                 {"balanced", c.wave_balanced},
                 {"value_m", c.wave_value_m},
                 {"crests", crests}};
  doc["note"] = r.note;
  return doc;
}
}  // namespace

Json to_json(const engine::SecondGenerationLevel1& s) {
  return {{"loadcase", s.loadcase},
          {"length_m", s.length_m},
          {"breadth_m", s.breadth_m},
          {"depth_m", s.depth_m},
          {"draught_m", s.draught_m},
          {"full_draught_m", s.full_draught_m},
          {"trim_m", s.trim_m},
          {"volume_m3", s.volume_m3},
          {"volume_to_depth_m3", s.volume_to_depth_m3},
          {"waterplane_area_m2", s.waterplane_area_m2},
          {"freeboard_ratio", s.freeboard_ratio},
          {"kb_m", s.kb_m},
          {"kg_m", s.kg_m},
          {"kg_fluid_m", s.kg_fluid_m},
          {"gm_m", s.gm_m},
          {"cm", s.cm},
          {"bilge_keel_area_m2", s.bilge_keel_area_m2},
          {"sharp_bilge", s.sharp_bilge},
          {"speed_m_s", optional_number(s.speed_m_s)},
          {"froude_number", optional_number(s.froude)},
          {"criteria", Json::array({check_json(s.pure_loss, false), check_json(s.parametric_roll, true)})}};
}

}  // namespace floodline::io
