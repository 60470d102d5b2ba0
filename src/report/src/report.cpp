// floodline report: computes each section's results, writes their data (CSV), draws them (gnuplot, SVG) and
// assembles one HTML file that needs nothing else: styles inline, figures as data URIs.
#include "floodline/report/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "builder.hpp"
#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/dynamics/floquet.hpp"
#include "floodline/dynamics/nonlinear.hpp"
#include "floodline/dynamics/ship_roll.hpp"
#include "floodline/io/json.hpp"
#include "floodline/regulations/intact.hpp"
#include "plot.hpp"

namespace floodline::report {
namespace detail {
namespace {

// ---- particulars and hydrostatic curves
// --------------------------------------------------------------------

void particulars(Builder& b) {
  b.progress("hydrostatic curves");
  const Ship& s = b.ship;
  const auto& hp = s.hull.particulars();
  b.html += "<section id=\"particulars\"><h2>Ship and hydrostatics</h2>\n";
  const double depth = s.hull.box_max()[2] - s.hull.box_min()[2];
  b.table({"quantity", "value"},
          {{"ship", html_escape(s.info.name)},
           {"type", !s.info.type                      ? "not given"
                    : *s.info.type == ShipType::cargo ? "cargo"
                                                      : "passenger"},
           {"hull", html_escape(s.hull_description)},
           {"L<sub>pp</sub> (m)", num(hp.length_m, 2)},
           {"B (m)", num(s.info.breadth_m, 2)},
           {"depth (m)", num(depth, 2)},
           {"L<sub>s</sub> (m)",
            s.info.subdivision_length_m ? num(*s.info.subdivision_length_m, 2) : "not given"},
           {"compartments", std::to_string(s.compartments.size())},
           {"load cases", std::to_string(s.loadcases.size())},
           {"damage cases", std::to_string(s.damage_cases.size())},
           {"sea water density (t/m³)", num(s.environment.water_density_t_per_m3, 4)}});
  std::vector<double> drafts;
  const double step = std::max(0.05, std::round(depth / 40.0 * 20.0) / 20.0);
  for (double t = step; t < 0.95 * depth + 1e-9; t += step) drafts.push_back(t);
  const auto table = hydrostatic_table(s, drafts, 0.0, 0.0);
  std::vector<std::vector<double>> rows;
  json jh = json::array();
  for (const auto& h : table) {
    rows.push_back({h.waterplane.draft_m, h.displacement_t, h.volume_m3, h.kb_m, h.kmt_m, h.lcb_m, h.lcf_m,
                    h.waterplane_area_m2, h.tpc_t_per_cm, h.mct_tm_per_cm, h.cb, h.cwp});
    jh.push_back({{"draft_m", h.waterplane.draft_m},
                  {"displacement_t", h.displacement_t},
                  {"kb_m", h.kb_m},
                  {"kmt_m", h.kmt_m},
                  {"lcb_m", h.lcb_m},
                  {"lcf_m", h.lcf_m},
                  {"waterplane_area_m2", h.waterplane_area_m2}});
  }
  b.doc["hydrostatics"] = jh;
  // BMt = It/∇ grows without bound as the draft goes to zero: the KB/KM panel shows the drafts that matter
  // (from a fifth of the depth), or the small drafts would squash the working range into the axis.
  double km_max = 0.0;
  for (const auto& h : table)
    if (h.waterplane.draft_m >= 0.2 * depth) km_max = std::max(km_max, h.kmt_m);
  const std::string km_range = km_max > 0 ? fmt::format("set xrange [0:{:.3f}]\n", 1.1 * km_max) : "";
  const std::string data = write_csv(b.dir, "hydrostatics",
                                     "draft_m,displacement_t,volume_m3,kb_m,kmt_m,lcb_m,lcf_m,"
                                     "waterplane_area_m2,tpc_t_per_cm,mct_tm_per_cm,cb,cwp",
                                     rows);
  const std::string f = "'" + data + "'";
  b.figure(
      "hydrostatics", "Hydrostatic curves",
      "Upright, even keel; drafts amidships. KM<sub>t</sub> = KB + BM<sub>t</sub> (its axis shows drafts "
      "from a fifth of the depth: at smaller drafts BM<sub>t</sub> grows beyond the working range).",
      900, 640,
      "set multiplot layout 2,2\nset ylabel 'draft (m)'\n"
      "set xlabel 'displacement (t)'\nplot " +
          f +
          " using 2:1 skip 1 with lines ls 1\n"
          "set xlabel 'height above keel (m)'\nset key bottom right\n" +
          km_range + "plot " + f + " using 4:1 skip 1 with lines ls 1 title 'KB', " + f +
          " using 5:1 skip 1 with lines ls 2 title 'KM_t'\nset autoscale x\n"
          "set xlabel 'from AP (m)'\nplot " +
          f + " using 6:1 skip 1 with lines ls 1 title 'LCB', " + f +
          " using 7:1 skip 1 with lines ls 2 title 'LCF'\n"
          "set xlabel 'waterplane area (m^2)'\nunset key\nplot " +
          f + " using 8:1 skip 1 with lines ls 3\nunset multiplot\n",
      data);
  b.html += "</section>\n";
}

// ---- intact stability ------------------------------------------------------------------------------------

// The weather criterion figure: GZ with lw1 and lw2, area a (lw2 above GZ, from the windward roll φ0 − φ1
// to the first intercept) and area b (GZ above lw2, up to φ2) shaded.
void weather_figure(Builder& b, const IntactCriteria& c, const std::string& id) {
  const auto& w = *c.weather;
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < c.heel_deg.size(); ++i) rows.push_back({c.heel_deg[i], c.gz_m[i]});
  const std::string data = write_csv(b.dir, id, "heel_deg,gz_m", rows);
  const double start = w.phi0_deg - w.phi1_deg;
  double first = w.phi0_deg;  // the first intercept of lw2 with GZ
  for (std::size_t i = 1; i < c.heel_deg.size(); ++i)
    if (c.gz_m[i - 1] <= w.lw2_m && c.gz_m[i] > w.lw2_m) {
      first = c.heel_deg[i - 1] +
              (c.heel_deg[i] - c.heel_deg[i - 1]) * (w.lw2_m - c.gz_m[i - 1]) / (c.gz_m[i] - c.gz_m[i - 1]);
      break;
    }
  const double x0 = std::floor(std::min(start, 0.0) / 10.0) * 10.0 - 5.0,
               x1 = std::min(90.0, w.phi2_deg + 15);
  const std::string body = fmt::format(
      "set title 'Weather criterion, {0} (IS Code 2.3)'\nset xlabel 'heel (deg)'\nset ylabel 'GZ (m)'\n"
      "set xrange [{1:.6g}:{2:.6g}]\nset key bottom right\nset xzeroaxis lt 1 lc rgb '#888888'\n"
      "lw1 = {3:.10g}\nlw2 = {4:.10g}\n"
      "set arrow 1 from {5:.6g}, graph 0 to {5:.6g}, graph 1 nohead dt 2 lc rgb '#888888'\n"
      "set label 1 'φ0 − φ1' at {5:.6g}, graph 0.95 right offset -0.5,0\n"
      "set arrow 2 from {6:.6g}, graph 0 to {6:.6g}, graph 1 nohead dt 2 lc rgb '#888888'\n"
      "set label 2 'φ2' at {6:.6g}, graph 0.95 left offset 0.5,0\n"
      "plot '{7}' using 1:(($1 >= {5:.10g} && $1 <= {8:.10g}) ? $2 : 1/0):(lw2) skip 1 with filledcurves "
      "fc rgb '#fdae6b' fs transparent solid 0.6 title 'area a {9:.4f} m·rad', "
      "'{7}' using 1:(($1 >= {8:.10g} && $1 <= {6:.10g}) ? $2 : 1/0):(lw2) skip 1 with filledcurves "
      "fc rgb '#9ecae1' fs transparent solid 0.6 title 'area b {10:.4f} m·rad', "
      "'{7}' using 1:2 skip 1 with lines ls 1 title 'GZ', lw1 with lines ls 2 dt 2 title 'l_{{w1}}', "
      "lw2 with lines ls 3 title 'l_{{w2}}'\n",
      gp_text(c.loadcase), x0, x1, w.lw1_m, w.lw2_m, start, w.phi2_deg, data, first, w.area_a_m_rad,
      w.area_b_m_rad);
  b.figure(id, "Weather criterion, " + c.loadcase,
           fmt::format("Severe wind and rolling (2008 IS Code, Part A, 2.3): l<sub>w1</sub> = {:.4f} m, "
                       "l<sub>w2</sub> = {:.4f} m; φ0 = {:.2f}°, φ1 = {:.2f}°, φ2 = {:.2f}°; area b {:.4f} "
                       "{} area a {:.4f} m·rad: {}.",
                       w.lw1_m, w.lw2_m, w.phi0_deg, w.phi1_deg, w.phi2_deg, w.area_b_m_rad,
                       w.area_b_m_rad >= w.area_a_m_rad ? "≥" : "&lt;", w.area_a_m_rad,
                       w.passes ? "passes" : "fails"),
           760, 420, body, data);
}

void criteria_table(Builder& b, const std::vector<regulations::IntactCriterion>& cs, bool first_at_most) {
  std::vector<std::vector<std::string>> rows_html;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const auto& c = cs[i];
    rows_html.push_back({html_escape(c.clause), html_escape(c.description), num(c.value, 4) + " " + c.unit,
                         (first_at_most && i == 0 ? "≤ " : "≥ ") + num(c.required, 3) + " " + c.unit,
                         c.passes ? "<span class=\"pass\">pass</span>" : "<span class=\"fail\">fail</span>"});
  }
  b.table({"clause", "criterion", "value", "required", ""}, rows_html, "criteria");
}

void intact(Builder& b) {
  const Ship& s = b.ship;
  b.html +=
      "<section id=\"intact\"><h2>Intact stability</h2>\n<p>Free-trim GZ curves at constant displacement, "
      "liquids levelled at each heel. Marks: the GM tangent (to 1 rad), 30° and 40°, GZ = 0.20 m, "
      "GZ<sub>max</sub>; "
      "criteria of the 2008 IS Code, Part A 2.2 (θf: the first unprotected opening to immerse), and the "
      "weather criterion of 2.3 where the ship file gives its windage.</p>\n";
  json jl = json::array();
  for (const LoadCase& lc : s.loadcases) {
    b.progress("intact GZ " + lc.name);
    const std::string id = "intact_gz_" + slug(lc.name);
    b.html += "<h3>Load case " + html_escape(lc.name) + "</h3>\n";
    std::optional<IntactCriteria> ic;
    try {
      ic = intact_criteria(s, lc);
    } catch (const InputError& e) {
      const std::string msg = "load case " + lc.name + ": " + e.problem();
      b.note(msg);
      b.figure(id, "Intact GZ, " + lc.name, "No intact equilibrium.", 760, 420,
               message_plot("Intact GZ, " + lc.name, msg), "");
      jl.push_back({{"name", lc.name}, {"status", "no_equilibrium"}});
      continue;
    }
    const IntactCriteria& c = *ic;
    const hull::Equilibrium& e = c.equilibrium;
    std::vector<std::vector<double>> rows;
    double gz_max = -1e9, at_max = 0.0;
    for (std::size_t i = 0; i < c.heel_deg.size(); ++i)
      if (c.heel_deg[i] >= 0.0 && c.heel_deg[i] <= 80.0) {
        rows.push_back({c.heel_deg[i], c.gz_m[i]});
        if (c.gz_m[i] > gz_max) {
          gz_max = c.gz_m[i];
          at_max = c.heel_deg[i];
        }
      }
    double range = 0.0;  // positive range from upright (to the first GZ < 0)
    for (std::size_t i = 1; i < rows.size(); ++i) {
      if (rows[i][1] < 0.0) {
        range =
            rows[i - 1][0] + (rows[i][0] - rows[i - 1][0]) * rows[i - 1][1] / (rows[i - 1][1] - rows[i][1]);
        break;
      }
      range = rows[i][0];
    }
    const std::string data = write_csv(b.dir, id, "heel_deg,gz_m", rows);
    const double gm = e.gm_m;
    std::string body = fmt::format(
        "set title 'Intact GZ, {} (GM {:.3f} m, draft {:.3f} m, trim {:.3f} m)'\n"
        "set xlabel 'heel (deg)'\nset ylabel 'GZ (m)'\nset xrange [0:80]\nset key top right\n"
        "set arrow 1 from 30, graph 0 to 30, graph 1 nohead dt 2 lc rgb '#888888'\n"
        "set arrow 2 from 40, graph 0 to 40, graph 1 nohead dt 2 lc rgb '#888888'\n"
        "set arrow 3 from 0,0.2 to 80,0.2 nohead dt 3 lc rgb '#2ca02c'\n"
        "set label 3 'GZ = 0.20 m' at 78,0.2 right offset 0,0.6 textcolor rgb '#2ca02c'\n"
        "set object 1 circle at {:.6f},{:.6f} size char 0.6 fc rgb '#d62728' fs solid front\n"
        "set label 4 sprintf('GZ_{{max}} %.3f m at %.0f°', {:.6f}, {:.6f}) at {:.6f},{:.6f} offset 1,1\n"
        "plot '{}' using 1:2 skip 1 with lines ls 1 title 'GZ', [0:57.2958] x*{:.8f}/57.2958 with lines ls 2 "
        "dt 4 "
        "title 'GM tangent'\n",
        gp_text(lc.name), gm, e.waterplane.draft_m, e.waterplane.trim_m, at_max, gz_max, gz_max, at_max,
        at_max, gz_max, data, gm);
    b.figure(
        id, "Intact GZ, " + lc.name,
        fmt::format("Δ {:.1f} t, KG {:.3f} m, GM {:.3f} m (fluid), GZ<sub>max</sub> {:.3f} m at {:.0f}°, "
                    "range {:.1f}°{}.",
                    e.displacement_t, e.centre_of_gravity_m[2], gm, gz_max, at_max, range,
                    c.downflooding_deg ? fmt::format(", θf {:.1f}° ({})", *c.downflooding_deg,
                                                     html_escape(c.downflooding_opening))
                                       : std::string()),
        760, 420, body, data);
    criteria_table(b, c.general, false);
    if (c.weather) {
      weather_figure(b, c, "weather_" + slug(lc.name));
      const auto& w = *c.weather;
      b.html += fmt::format(
          "<p>Windage A {:.1f} m², centroid {:.2f} m above the keel, Z {:.3f} m; T = {:.2f} s (C {:.4f}), "
          "X1 {:.3f}, X2 {:.3f}, k {:.3f}, s {:.4f}, r {:.3f} (OG = KG − d = {:.3f} m).</p>\n",
          c.windage.area_m2, c.windage.centroid_z_m, c.windage.lever_m, w.roll_period_s, w.c, w.x1, w.x2, w.k,
          w.s, w.r, w.og_m);
      criteria_table(b, w.criteria, true);
      for (const auto& m : w.warnings) b.note("weather criterion, " + lc.name + ": " + m);
    } else {
      b.html += "<p>Weather criterion (2.3) not evaluated: " + html_escape(c.weather_absent) + ".</p>\n";
    }
    const json jc = json::parse(io::to_json(c).dump());  // io writes ordered JSON; the report keeps its own
    jl.push_back({{"name", lc.name},
                  {"status", "converged"},
                  {"gm_m", gm},
                  {"draft_m", e.waterplane.draft_m},
                  {"trim_m", e.waterplane.trim_m},
                  {"gz_max_m", gz_max},
                  {"range_deg", range},
                  {"criteria", jc["general"]},
                  {"weather", jc["weather"]}});
  }
  b.doc["intact"] = jl;
  b.html += "</section>\n";
}

// ---- damage stability -----------------------------------------------------------------------------------

void damage(Builder& b) {
  const Ship& s = b.ship;
  b.html += "<section id=\"damage\"><h2>Damage stability</h2>\n";
  if (s.damage_cases.empty()) {
    b.absent("The ship file lists no damage cases (damage_cases:), so this section has none to show.");
    b.html += "</section>\n";
    return;
  }
  const LoadCase& lc = damage_loadcase(s, b.opt);
  b.html +=
      "<p>Lost buoyancy (SOLAS II-1/7-2), load case " + html_escape(lc.name) +
      "; a breached tank loses its liquid. GZ from the equilibrium heel θ<sub>e</sub> in the direction of "
      "the "
      "heel; marked: θ<sub>e</sub>, GZ<sub>max</sub>, θ<sub>v</sub> (GZ vanishes or an unprotected opening "
      "immerses) and the positive range (shaded).</p>\n";
  std::vector<std::vector<std::string>> rows_html;
  json jd = json::array();
  std::string figures_html;
  for (const auto& dc : s.damage_cases) {
    b.progress("damage " + dc.name);
    compartments::FloodingOptions fo;
    fo.gz_extent_deg = 60.0;
    const auto r = damage_stability(s, lc, dc, fo);
    std::string names;
    for (const auto& c : r.compartments) names += (names.empty() ? "" : ", ") + c;
    const std::string id = "damage_gz_" + slug(dc.name);
    const std::string title = "GZ after damage " + dc.name + " (" + names + ")";
    const bool answer = r.status != compartments::DamageStatus::sinks &&
                        r.status != compartments::DamageStatus::no_equilibrium &&
                        r.status != compartments::DamageStatus::capsizes;
    const auto& e = r.equilibrium;
    // The record the command line writes for this result (io's serialiser), in report.json's key order.
    const json j = json::parse(io::to_json(r).dump());
    if (!answer) {
      const std::string msg = "damage " + dc.name + " (" + names + "): " + compartments::to_string(r.status) +
                              (r.message.empty() ? "" : " — " + r.message);
      b.notes.push_back(msg);
      figures_html += b.figure_html(
          id, title, html_escape(msg), 560, 340,
          message_plot(title, "the ship " + std::string(compartments::to_string(r.status))), "");
      rows_html.push_back(
          {html_escape(dc.name), html_escape(names),
           "<span class=\"fail\">" + std::string(compartments::to_string(r.status)) + "</span>", "–", "–",
           "–", "–", "–", "–", "–", "–"});
      jd.push_back(j);
      continue;
    }
    std::vector<std::vector<double>> rows;
    for (const auto& p : r.gz)
      rows.push_back({p.heel_rad * kDegPerRad * r.heel_direction,  // both in the direction of the heel
                      p.status == hull::EquilibriumStatus::converged ? p.gz_m * r.heel_direction : kNaN});
    const std::string data = write_csv(b.dir, id, "heel_deg_in_heel_direction,gz_m", rows);
    const double te = std::abs(e.attitude.heel_rad) * kDegPerRad,
                 tv = r.theta_v_rad * kDegPerRad * r.heel_direction;
    const double tmax = r.heel_at_gz_max_rad * kDegPerRad * r.heel_direction;
    // Cut by the computed range (GZ still positive at its end): the range is at least the value shown, and
    // so is GZmax when it sits at that end.
    const bool cut = !r.vanishing_found && !r.theta_v_by_opening;
    const std::string at_least_range = cut ? "≥ " : "";
    const std::string at_least_gz = cut && std::abs(tmax - tv) < 1e-9 ? "≥ " : "";
    // Headroom above GZmax keeps its label under the θ_e and θ_v labels at the top of the frame.
    const double y_top = std::max(0.05, 1.45 * r.gz_max_m);
    const std::string body = fmt::format(
        "set title '{}'\nset xlabel 'heel (deg, in the direction of the equilibrium heel)'\nset ylabel 'GZ "
        "(m)'\n"
        "set xzeroaxis lt -1\n"
        "set arrow 1 from {:.5f}, graph 0 to {:.5f}, graph 1 nohead dt 2 lc rgb '#1f77b4'\n"
        "set label 1 'θ_e {:.1f}°' at {:.5f}, graph 0.95 offset 0.5,0 front\n"
        "set arrow 2 from {:.5f}, graph 0 to {:.5f}, graph 1 nohead dt 2 lc rgb '#d62728'\n"
        "set label 2 '{}θ_v {:.1f}°' at {:.5f}, graph 0.87 right offset -0.5,0 front\nset key bottom center\n"
        "set yrange [*:{:.6f}]\n"
        "set object 1 circle at {:.5f},{:.6f} size char 0.6 fc rgb '#d62728' fs solid front\n"
        "set label 3 '{}GZ_{{max}} {:.3f} m' at {:.5f},{:.6f} center offset 0,1.2 front\n"
        "plot '{}' using 1:($1>={:.5f} && $1<={:.5f} && $2>0 ? $2 : 1/0) skip 1 with filledcurves y=0 "
        "fc rgb '#c6dbef' title 'range {}{:.1f}°', '{}' using 1:2 skip 1 with lines ls 1 title 'GZ'\n",
        gp_text(title), te, te, te, te, tv, tv, at_least_range, tv, tv, y_top, tmax, r.gz_max_m, at_least_gz,
        r.gz_max_m, tmax, r.gz_max_m, data, te, tv, at_least_range, r.range_rad * kDegPerRad, data);
    figures_html +=
        b.figure_html(id, title,
                      fmt::format("{}: heel {}°, GM {} m, GZ<sub>max</sub> {}{} m, range {}{}°.",
                                  compartments::to_string(r.status), num(e.attitude.heel_rad * kDegPerRad, 2),
                                  num(e.gm_m, 3), at_least_gz, num(r.gz_max_m, 3), at_least_range,
                                  num(r.range_rad * kDegPerRad, 1)),
                      560, 340, body, data);
    rows_html.push_back(
        {html_escape(dc.name), html_escape(names),
         r.status == compartments::DamageStatus::survives
             ? "survives"
             : "<span class=\"fail\">" + std::string(compartments::to_string(r.status)) + "</span>",
         num(e.waterplane.draft_m, 3), num(e.attitude.heel_rad * kDegPerRad, 2), num(e.waterplane.trim_m, 3),
         num(e.gm_m, 3), at_least_gz + num(r.gz_max_m, 3), at_least_range + num(r.range_rad * kDegPerRad, 1),
         num(r.theta_v_rad * r.heel_direction * kDegPerRad, 1) +
             (r.theta_v_by_opening ? " (" + html_escape(r.theta_v_opening) + ")" : ""),
         r.deck_edge.least_m ? num(*r.deck_edge.least_m, 3) : "–"});
    if (const auto note = io::deck_immersed_note(r)) b.notes.push_back("damage " + dc.name + ": " + *note);
    jd.push_back(j);
  }
  b.table({"case", "breached", "status", "draft (m)", "heel (deg)", "trim (m)", "GM (m)", "GZmax (m)",
           "range (deg)", "θv (deg)", "deck freeboard (m)"},
          rows_html);
  b.html += "<div class=\"grid\">\n" + figures_html + "</div>\n</section>\n";
  b.doc["damage"] = {{"loadcase", lc.name}, {"cases", jd}};
}

// ---- probabilistic index ----------------------------------------------------------------------------------

void index(Builder& b) {
  const Ship& s = b.ship;
  b.html += "<section id=\"index\"><h2>Probabilistic damage stability (SOLAS II-1 Part B-1)</h2>\n";
  if (!s.subdivision) {
    b.absent("The ship file has no subdivision: section, so the SOLAS index is not computed.");
    b.html += "</section>\n";
    return;
  }
  if (!b.opt.index) {
    b.html += "<p>The index was not computed: the report was asked to leave it out.</p>\n";  // a choice, not
                                                                                             // a finding
    b.html += "</section>\n";
    return;
  }
  b.progress("SOLAS index");
  regulations::IndexOptions index_options;
  index_options.stop_gz_curves_at_targets = !b.opt.full_gz_curves;
  const auto r = subdivision_index(s, std::nullopt, index_options);
  if (r.status != regulations::IndexStatus::computed) {
    b.note("No SOLAS index: " + r.message + ".");
    b.doc["index"] = {{"status", regulations::to_string(r.status)}, {"message", r.message}};
    b.html += "</section>\n";
    return;
  }
  if (const auto note = io::index_deck_note(r)) b.note("Index: " + *note);
  std::vector<std::vector<std::string>> rows;
  json jp = json::array();
  for (int k = 0; k < 3; ++k) {
    const auto& p = r.partial[k];
    const char* dn = io::draught_name(p.draught);
    rows.push_back(
        {dn, html_escape(p.loadcase), num(p.draft_m, 3), num(p.index, 5), num(p.floor, 5),
         p.index >= p.floor ? "<span class=\"pass\">≥ floor</span>" : "<span class=\"fail\">below</span>"});
    jp.push_back({{"draught", dn},
                  {"loadcase", p.loadcase},
                  {"draft_m", p.draft_m},
                  {"index", p.index},
                  {"floor", p.floor}});
  }
  b.html +=
      fmt::format("<p class=\"verdict {}\">A = {:.5f} {} R = {:.5f}: {}{}</p>\n", r.passes ? "pass" : "fail",
                  r.attained_index, r.attained_index >= r.required_index ? "≥" : "<", r.required_index,
                  r.passes ? "passes" : "fails", r.reason.empty() ? "" : " — " + html_escape(r.reason));
  b.table({"draught", "load case", "draft (m)", "partial index", "floor", ""}, rows);
  b.doc["index"] = {{"attained", r.attained_index},
                    {"required", r.required_index},
                    {"passes", r.passes},
                    {"reason", r.reason},
                    {"partial", jp},
                    {"cases", r.cases.size()}};
  // Per zone group: Σ p·s and Σ p over its cases (sides, barriers), weighted over the draughts.
  std::map<std::pair<int, int>, std::pair<double, double>> groups;  // (first,last) -> (Σ w p s, Σ w p)
  for (std::size_t k = 0; k < r.results.size(); ++k) {
    const auto& cr = r.results[k];
    const auto& gc = r.cases[cr.case_index];
    const double w = regulations::kDraughtWeight[static_cast<int>(cr.draught)];
    const double side = gc.side == regulations::DamageSide::both ? 1.0 : 0.5;
    auto& g = groups[{gc.first_zone, gc.last_zone}];
    g.first += w * cr.contribution;
    g.second += w * gc.p * side;
  }
  std::vector<std::vector<double>> tri;
  for (const auto& [key, v] : groups)
    tri.push_back({0.5 * (key.first + key.second), static_cast<double>(key.second - key.first + 1),
                   static_cast<double>(key.first), static_cast<double>(key.second),
                   v.second > 0 ? v.first / v.second : kNaN, v.first, v.second});
  const std::string data =
      write_csv(b.dir, "index_zone_groups", "centre_zone,zones,first_zone,last_zone,s,ps,p", tri);
  const int nz = static_cast<int>(s.subdivision->data.zones_x_m.size()) - 1;
  const std::string common = fmt::format(
      "set xrange [0.5:{0}.5]\nset yrange [0.5:{0}.5]\nset xtics 1\nset ytics 1\nset xlabel 'zone (from "
      "aft)'\n"
      "set ylabel 'zones damaged together'\nset style fill solid 1.0 border lc rgb 'white'\nset grid front\n",
      nz);
  b.figure("index_triangle", "Damage-case map: s per zone group",
           "Each cell one group of adjacent zones (single zones at the bottom), coloured by the group's s "
           "(Σp·s/Σp over its sides and barriers, draughts weighted 0.4/0.4/0.2), as in the study's Fig. 8.",
           760, 560,
           common +
               "set title 'Survival probability s of each zone group'\nset cbrange [0:1]\nset cblabel 's'\n"
               "set palette defined (0 '#b2182b', 0.5 '#fddbc7', 0.8 '#d1e5f0', 1 '#2166ac')\n"
               "plot '" +
               data + "' using 1:2:(0.5):(0.5):5 skip 1 with boxxyerror fc palette\n",
           data);
  b.figure("index_contribution", "Damage-case map: contribution p·s",
           "The same cells coloured by the group's contribution to A (Σ p·s, weighted over the draughts).",
           760, 560,
           common +
               "set title 'Contribution p·s of each zone group'\nset cblabel 'p·s'\n"
               "set palette defined (0 '#f7fbff', 1 '#08306b')\n"
               "plot '" +
               data + "' using 1:2:(0.5):(0.5):6 skip 1 with boxxyerror fc palette\n",
           data);
  std::vector<std::vector<double>> bars = {{0, r.partial[0].index, r.partial[0].floor},
                                           {1, r.partial[1].index, r.partial[1].floor},
                                           {2, r.partial[2].index, r.partial[2].floor},
                                           {3, r.attained_index, r.required_index}};
  const std::string bdata = write_csv(b.dir, "index_summary", "bar,index,required", bars);
  b.figure(
      "index_summary", "Attained against required index",
      "A_s, A_p, A_l against their floors, and A against R (SOLAS II-1/6 and 7).", 640, 400,
      fmt::format(
          "set title 'A = {:.4f}, R = {:.4f}'\nset yrange [0:1.05]\nset boxwidth 0.6\n"
          "set style fill solid 0.8\nset xtics ('A_s' 0, 'A_p' 1, 'A_l' 2, 'A' 3)\nset xrange [-0.6:3.6]\n"
          "set key top left\nplot '{}' using 1:2 skip 1 with boxes lc rgb '#4a90d9' title 'attained', "
          "'' using 1:3:(0.3) skip 1 with xerrorbars pt 0 lw 3 lc rgb '#d62728' title 'required / floor'\n",
          r.attained_index, r.required_index, bdata),
      bdata);
  // The per-case bookkeeping a class society asks for: every case at every draught.
  std::vector<std::vector<double>> cases;
  std::string case_rows;
  const char* side_name[3] = {"port", "starboard", "both"};
  for (std::size_t k = 0; k < r.results.size(); ++k) {
    const auto& cr = r.results[k];
    const auto& gc = r.cases[cr.case_index];
    const int d = static_cast<int>(cr.draught);
    const int side = gc.side == regulations::DamageSide::port        ? 0
                     : gc.side == regulations::DamageSide::starboard ? 1
                                                                     : 2;
    // θe, GZmax and range belong to a floating position: a case without one leaves them empty in the CSV
    // (write_csv writes NaN so) and names its status in the table.
    const bool floats = compartments::has_gz_figures(cr.status);
    const double none = std::numeric_limits<double>::quiet_NaN();
    cases.push_back({static_cast<double>(d), static_cast<double>(gc.first_zone),
                     static_cast<double>(gc.last_zone), static_cast<double>(side),
                     static_cast<double>(gc.barrier), gc.b_m, gc.p, gc.r, cr.v, cr.s, cr.contribution,
                     floats ? cr.theta_e_deg : none, floats ? cr.gz_max_m : none,
                     floats ? cr.range_deg : none, cr.gz_stopped_at_targets ? 1.0 : 0.0});
    std::string names;
    for (std::size_t c : gc.compartments) names += (names.empty() ? "" : ", ") + s.compartments[c].name;
    const std::string figures =
        floats ? fmt::format("<td>{:.2f}</td><td>{}{:.3f}</td><td>{}{:.1f}</td>", cr.theta_e_deg,
                             cr.gz_stopped_at_targets ? "≥ " : "", cr.gz_max_m,
                             cr.gz_stopped_at_targets ? "≥ " : "", cr.range_deg)
               : fmt::format("<td colspan=\"3\">{}</td>", compartments::to_string(cr.status));
    case_rows += fmt::format(
        "<tr><td>{}</td><td>{}–{}</td><td>{}</td><td>{}</td><td>{:.3f}</td><td>{:.6f}</td><td>{:.4f}</td>"
        "<td>{:.4f}</td><td>{:.6f}</td>{}<td>{}</td></tr>\n",
        io::draught_name(cr.draught), gc.first_zone, gc.last_zone, side_name[side], gc.barrier, gc.b_m, gc.p,
        cr.v, cr.s, cr.contribution, figures, html_escape(names));
  }
  const std::string cdata = write_csv(
      b.dir, "index_cases",
      "draught(0=ds;1=dp;2=dl),first_zone,last_zone,side(0=port;1=starboard;2=both),barrier,b_m,p,r,v,s,"
      "contribution,theta_e_deg,gz_max_m,range_deg,gz_stopped_at_targets(1=GZmax and range are lower bounds)",
      cases);
  b.html += fmt::format(
      "<details><summary>Every damage case ({} rows: zone group, side, barrier, p, v, s and p·s at each "
      "draught; "
      "<a href=\"{}\">CSV</a>)</summary>\n<table><thead><tr><th>draught</th><th>zones</th><th>side</th>"
      "<th>barrier</th><th>b (m)</th><th>p</th><th>v</th><th>s</th><th>contribution</th><th>θe (deg)</th>"
      "<th>GZmax (m)</th><th>range "
      "(deg)</th><th>breached</th></tr></thead><tbody>\n{}</tbody></table>{}</details>\n",
      r.results.size(), cdata, case_rows,
      std::any_of(r.results.begin(), r.results.end(), [](const auto& c) { return c.gz_stopped_at_targets; })
          ? "<p>GZmax and range marked ≥ are lower bounds: the curve stopped once s could no longer change "
            "(GZ positive over the range target and up to the GZmax target, on a passenger ship also where "
            "s_mom is 1). <code>floodline report --full-curves</code> runs every curve in full.</p>\n"
          : "");
  b.html += "</section>\n";
}

const char* kStyle =
    R"(body{font-family:'DejaVu Sans',Arial,sans-serif;margin:2em auto;max-width:1200px;color:#222}
h1{font-size:1.6em}h2{border-bottom:2px solid #4a90d9;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:1em 0;font-size:.92em}th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}
th{background:#eef3fa}td:first-child,th:first-child{text-align:left}figure{margin:1em 0}
figure img{max-width:100%;height:auto;border:1px solid #eee}figcaption{font-size:.9em;color:#444;max-width:900px}
.grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(540px,1fr));gap:.5em}
.pass{color:#1a7f37;font-weight:bold}.fail{color:#b00020;font-weight:bold}.note{color:#b00020}.absent{color:#555;font-style:italic}
.verdict{font-size:1.2em}nav a{margin-right:1em})";

// Checks, once the page has loaded, that every figure decoded to a non-empty image; the result is on <body>
// (data-figures, data-figures-ok) for the browser test and shown at the top of the page if something is off.
const char* kCheck = R"(<script>
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.querySelectorAll('figure img'));
  var ok = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0 && i.naturalHeight > 0; });
  document.body.setAttribute('data-figures', String(imgs.length));
  document.body.setAttribute('data-figures-ok', String(ok.length));
  if (ok.length !== imgs.length) {
    var p = document.createElement('p');
    p.className = 'note';
    p.textContent = (imgs.length - ok.length) + ' figure(s) failed to display.';
    document.body.insertBefore(p, document.body.firstChild);
  }
});
</script>)";

}  // namespace
}  // namespace detail

using namespace detail;

void ReportOptions::validate() const {
  if (output_dir.empty()) throw InputError("report output folder", "none given", "name a folder");
  if (gnuplot.empty()) throw InputError("report gnuplot", "no program named", "gnuplot");
  if (omega_rad_s && !(*omega_rad_s > 0 && std::isfinite(*omega_rad_s)))
    throw InputError("report encounter frequency", "must be positive and finite", "give ω in rad/s");
  if (alpha && !(*alpha > 0 && std::isfinite(*alpha)))
    throw InputError("report alpha", "must be positive and finite", "the study's α is 3.783");
}

ReportResult write_report(const Ship& ship, const ReportOptions& options) {
  options.validate();
  const fs::path dir = fs::absolute(options.output_dir);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec))
      throw InputError(options.output_dir, "the report folder is a file", "give the path of a folder");
    const bool empty = fs::is_empty(dir, ec);
    if (!empty && !fs::exists(dir / kReportMarker, ec) && !options.overwrite)
      throw ReportFolderInUse(options.output_dir,
                              "the folder is not empty and holds no previous floodline report",
                              "give a new or empty folder, or allow overwriting it");
  }
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(options.output_dir, "cannot create the report folder: " + ec.message(),
                     "give a folder you can write");
  std::ofstream(dir / kReportMarker) << "floodline report of " << ship.source_path << "\n";
  Builder b{ship, options, dir, {}, {}, {}, json::object(), 0, 0, {}};
  // The steps the sections report: particulars, each load case, each damage case, the index, γ, the seven
  // of the roll section, and the waves section's criteria, GM per load case and GZ (a section that stops
  // early leaves the count short: the last call completes it).
  b.steps = 1 + static_cast<int>(ship.loadcases.size()) + static_cast<int>(ship.damage_cases.size()) +
            (ship.subdivision && options.index ? 1 : 0) + (ship.damage_cases.empty() ? 0 : 1) +
            (ship.roll ? 7 : 0) + (ship.loadcases.empty() ? 0 : 2 + static_cast<int>(ship.loadcases.size()));
  // The encounter frequency: given, or twice the natural roll frequency of the damage load case.
  double omega_e = options.omega_rad_s.value_or(kNaN);
  if (!options.omega_rad_s && ship.roll && !ship.loadcases.empty())
    omega_e = 2.0 * natural_roll_frequency(ship, damage_loadcase(ship, options));
  b.doc["ship"] = ship.info.name;
  b.doc["source"] = ship.source_path;
  b.doc["encounter_frequency_rad_s"] = jnum(omega_e);
  particulars(b);
  arrangement(b);
  intact(b);
  damage(b);
  index(b);
  // GM after every damage case in every load case, once: for the γ plot and the Mathieu operating points.
  const dynamics::GmTable gm =
      ship.damage_cases.empty() ? dynamics::GmTable{} : damage_gm_table(ship, options.damaged_gm);
  gamma_radial(b, omega_e, gm);
  waves(b, omega_e);
  roll(b, omega_e, gm);
  if (b.step < b.steps && options.progress)
    options.progress({"report", static_cast<std::size_t>(b.steps), static_cast<std::size_t>(b.steps)});
  b.doc["notes"] = b.notes;
  json jf = json::array();
  for (const auto& f : b.figures)
    jf.push_back({{"id", f.id}, {"title", f.title}, {"svg", f.svg_file}, {"data", f.data_file}});
  b.doc["figures"] = jf;

  std::string page =
      "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>floodline report: " +
      html_escape(ship.info.name) + "</title><style>" + kStyle + "</style></head><body>\n";
  page +=
      "<h1>floodline report: " + html_escape(ship.info.name) + "</h1>\n<p>From " +
      html_escape(ship.source_path) +
      ". Every figure's data is in data/ (CSV) and report.json; figures/ has each as SVG with the gnuplot "
      "script that drew it.</p>\n<nav><a href=\"#particulars\">ship</a><a href=\"#intact\">intact</a>"
      "<a href=\"#damage\">damage</a><a href=\"#index\">index</a><a href=\"#gamma\">γ</a>"
      "<a href=\"#waves\">waves</a><a href=\"#roll\">roll</a></nav>\n";
  if (!b.notes.empty()) {
    std::string notes = "<div class=\"notes\"><h2>Findings to note</h2><ul>";
    for (const auto& n : b.notes) notes += "<li class=\"note\">" + html_escape(n) + "</li>";
    page += sanitize_html(notes + "</ul></div>\n");
  }
  // The one place text reaches the page: whatever a section forgot to escape is escaped here.
  page += sanitize_html(b.html) + kCheck + "\n</body></html>\n";
  ReportResult out;
  out.html_path = (dir / "report.html").string();
  out.json_path = (dir / "report.json").string();
  std::ofstream(out.html_path) << page;
  {
    io::Json notes;
    io::add_ship_notes(notes, ship);
    for (const auto& [key, value] : notes.items()) b.doc[key] = json::parse(value.dump());
  }
  std::ofstream(out.json_path) << b.doc.dump(2) << "\n";
  out.figures = b.figures;
  out.notes = b.notes;
  return out;
}

}  // namespace floodline::report
