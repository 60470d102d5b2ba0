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
#include <sstream>
#include <stdexcept>

#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/dynamics/floquet.hpp"
#include "floodline/dynamics/nonlinear.hpp"
#include "floodline/dynamics/ship_roll.hpp"
#include "floodline/io/json.hpp"
#include "floodline/regulations/intact.hpp"
#include "plot.hpp"

namespace floodline::report {
using namespace engine;  // the report renders engine results
namespace plot = detail;

namespace fs = std::filesystem;
using json = nlohmann::json;
using detail::gp_text;
using detail::html_escape;
using detail::sanitize_html;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string num(double v, int decimals) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, decimals) : std::string("–");
}
json jnum(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

// File-safe id of a name.
std::string slug(const std::string& s) {
  std::string o;
  for (char c : s) o += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return o;
}

struct Builder {
  const Ship& ship;
  const ReportOptions& opt;
  fs::path dir;
  std::string html;  // body
  std::vector<ReportFigure> figures;
  std::vector<std::string> notes;
  json doc;
  int step = 0, steps = 0;

  void progress(const std::string& what) {
    ++step;
    if (opt.progress)
      opt.progress({what, static_cast<std::size_t>(std::min(step, steps)), static_cast<std::size_t>(steps)});
  }

  // Draws a figure and returns its HTML (to place where the caller wants it).
  std::string figure_html(const std::string& id, const std::string& title, const std::string& caption, int w,
                          int h, const std::string& body, const std::string& data_file) {
    const std::string svg = plot::render_svg(dir, opt.gnuplot, id, w, h, body);
    figures.push_back({id, title, "figures/" + id + ".svg", data_file});
    return fmt::format(
        "<figure id=\"fig-{0}\"><img alt=\"{1}\" width=\"{2}\" height=\"{3}\" "
        "src=\"data:image/svg+xml;base64,{4}\"><figcaption><b>{1}.</b> {5}{6}</figcaption></figure>\n",
        id, html_escape(title), w, h, plot::base64(svg), caption,
        data_file.empty()
            ? std::string()
            : " <a href=\"" + data_file + "\">data</a> · <a href=\"figures/" + id + ".svg\">svg</a>");
  }
  // Draws a figure and adds it to the HTML.
  void figure(const std::string& id, const std::string& title, const std::string& caption, int w, int h,
              const std::string& body, const std::string& data_file) {
    html += figure_html(id, title, caption, w, h, body, data_file);
  }

  void note(const std::string& text) {
    notes.push_back(text);
    html += "<p class=\"note\">" + html_escape(text) + "</p>\n";
  }

  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
             const std::string& cls = "") {
    html += "<table" + (cls.empty() ? std::string() : " class=\"" + cls + "\"") + "><thead><tr>";
    for (const auto& h : head) html += "<th>" + html_escape(h) + "</th>";
    html += "</tr></thead><tbody>\n";
    for (const auto& r : rows) {
      html += "<tr>";
      for (const auto& c : r) html += "<td>" + c + "</td>";
      html += "</tr>\n";
    }
    html += "</tbody></table>\n";
  }
};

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
           {"type", s.info.type == ShipType::cargo ? "cargo" : "passenger"},
           {"hull", html_escape(s.hull_description)},
           {"L<sub>pp</sub> (m)", num(hp.length_m, 2)},
           {"B (m)", num(s.info.breadth_m, 2)},
           {"depth (m)", num(depth, 2)},
           {"L<sub>s</sub> (m)", num(s.info.subdivision_length_m, 2)},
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
  const std::string data = plot::write_csv(b.dir, "hydrostatics",
                                           "draft_m,displacement_t,volume_m3,kb_m,kmt_m,lcb_m,lcf_m,"
                                           "waterplane_area_m2,tpc_t_per_cm,mct_tm_per_cm,cb,cwp",
                                           rows);
  const std::string f = "'" + data + "'";
  b.figure("hydrostatics", "Hydrostatic curves",
           "Upright, even keel; drafts amidships. KM<sub>t</sub> = KB + BM<sub>t</sub>.", 900, 640,
           "set multiplot layout 2,2\nset ylabel 'draft (m)'\n"
           "set xlabel 'displacement (t)'\nplot " +
               f +
               " using 2:1 skip 1 with lines ls 1\n"
               "set xlabel 'height above keel (m)'\nset key bottom right\nplot " +
               f + " using 4:1 skip 1 with lines ls 1 title 'KB', " + f +
               " using 5:1 skip 1 with lines ls 2 title 'KM_t'\n"
               "set xlabel 'from AP (m)'\nplot " +
               f + " using 6:1 skip 1 with lines ls 1 title 'LCB', " + f +
               " using 7:1 skip 1 with lines ls 2 title 'LCF'\n"
               "set xlabel 'waterplane area (m^2)'\nunset key\nplot " +
               f + " using 8:1 skip 1 with lines ls 3\nunset multiplot\n",
           data);
  b.html += "</section>\n";
}

// ---- intact stability ------------------------------------------------------------------------------------

void intact(Builder& b) {
  const Ship& s = b.ship;
  b.html +=
      "<section id=\"intact\"><h2>Intact stability</h2>\n<p>Free-trim GZ curves at constant displacement, "
      "liquids levelled at each heel. Marks: the GM tangent (to 1 rad), 30° and 40°, GZ = 0.20 m, "
      "GZ<sub>max</sub>; "
      "criteria of the 2008 IS Code, Part A 2.2 (no downflooding angle given).</p>\n";
  json jl = json::array();
  std::vector<double> heels;
  for (int d = 0; d <= 80; ++d) heels.push_back(d);
  for (const LoadCase& lc : s.loadcases) {
    b.progress("intact GZ " + lc.name);
    const IntactStability st = intact_stability(s, lc, heels);
    const std::string id = "intact_gz_" + slug(lc.name);
    const hull::Equilibrium& e = st.equilibrium;
    b.html += "<h3>Load case " + html_escape(lc.name) + "</h3>\n";
    if (e.status != hull::EquilibriumStatus::converged) {
      const std::string msg = "load case " + lc.name + ": " + hull::to_string(e.status) +
                              (e.message.empty() ? "" : " — " + e.message);
      b.note(msg);
      b.figure(id, "Intact GZ, " + lc.name, "No intact equilibrium.", 760, 420,
               plot::message_plot("Intact GZ, " + lc.name, msg), "");
      jl.push_back({{"name", lc.name}, {"status", hull::to_string(e.status)}});
      continue;
    }
    std::vector<std::vector<double>> rows;
    std::vector<double> h, g;
    for (const auto& p : st.gz.points) {
      const bool ok = p.status == hull::EquilibriumStatus::converged;
      rows.push_back({p.heel_rad * kDegPerRad, ok ? p.gz_m : kNaN});
      if (ok) {
        h.push_back(p.heel_rad * kDegPerRad);
        g.push_back(p.gz_m);
      }
    }
    const std::string data = plot::write_csv(b.dir, id, "heel_deg,gz_m", rows);
    const auto crit = regulations::is_code_general_criteria(h, g, e.gm_m);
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
        gp_text(lc.name), gm, e.waterplane.draft_m, e.waterplane.trim_m,
        st.gz.heel_at_gz_max_rad * kDegPerRad, st.gz.gz_max_m, st.gz.gz_max_m,
        st.gz.heel_at_gz_max_rad * kDegPerRad, st.gz.heel_at_gz_max_rad * kDegPerRad, st.gz.gz_max_m, data,
        gm);
    b.figure(
        id, "Intact GZ, " + lc.name,
        fmt::format("Δ {:.1f} t, KG {:.3f} m, GM {:.3f} m (fluid), GZ<sub>max</sub> {:.3f} m at {:.0f}°, "
                    "range {:.1f}°.",
                    e.displacement_t, e.centre_of_gravity_m[2], gm, st.gz.gz_max_m,
                    st.gz.heel_at_gz_max_rad * kDegPerRad, st.gz.range_rad * kDegPerRad),
        760, 420, body, data);
    std::vector<std::vector<std::string>> rows_html;
    json jc = json::array();
    for (const auto& c : crit) {
      rows_html.push_back(
          {html_escape(c.clause), html_escape(c.description), num(c.value, 4) + " " + c.unit,
           "≥ " + num(c.required, 3) + " " + c.unit,
           c.passes ? "<span class=\"pass\">pass</span>" : "<span class=\"fail\">fail</span>"});
      jc.push_back({{"clause", c.clause},
                    {"description", c.description},
                    {"value", c.value},
                    {"required", c.required},
                    {"unit", c.unit},
                    {"passes", c.passes}});
    }
    b.table({"clause", "criterion", "value", "required", ""}, rows_html, "criteria");
    jl.push_back({{"name", lc.name},
                  {"status", "converged"},
                  {"gm_m", gm},
                  {"draft_m", e.waterplane.draft_m},
                  {"trim_m", e.waterplane.trim_m},
                  {"gz_max_m", st.gz.gz_max_m},
                  {"range_deg", st.gz.range_rad * kDegPerRad},
                  {"criteria", jc}});
  }
  b.doc["intact"] = jl;
  b.html += "</section>\n";
}

// ---- damage stability -----------------------------------------------------------------------------------

const LoadCase& damage_loadcase(const Ship& s, const ReportOptions& o) {
  if (!o.damage_loadcase.empty()) return s.loadcase(o.damage_loadcase);
  if (s.subdivision && !s.subdivision->ds.empty()) return s.loadcase(s.subdivision->ds);
  if (s.loadcases.empty())
    throw InputError(s.source_path, "the ship file has no load cases", "add loadcases");
  return s.loadcases.front();
}

void damage(Builder& b) {
  const Ship& s = b.ship;
  b.html += "<section id=\"damage\"><h2>Damage stability</h2>\n";
  if (s.damage_cases.empty()) {
    b.note("The ship file lists no damage cases.");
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
    json j = {
        {"name", dc.name}, {"compartments", r.compartments}, {"status", compartments::to_string(r.status)}};
    if (!answer) {
      const std::string msg = "damage " + dc.name + " (" + names + "): " + compartments::to_string(r.status) +
                              (r.message.empty() ? "" : " — " + r.message);
      b.notes.push_back(msg);
      figures_html += b.figure_html(
          id, title, html_escape(msg), 560, 340,
          plot::message_plot(title, "the ship " + std::string(compartments::to_string(r.status))), "");
      rows_html.push_back(
          {html_escape(dc.name), html_escape(names),
           "<span class=\"fail\">" + std::string(compartments::to_string(r.status)) + "</span>", "–", "–",
           "–", "–", "–", "–", "–"});
      j["message"] = r.message;
      jd.push_back(j);
      continue;
    }
    std::vector<std::vector<double>> rows;
    for (const auto& p : r.gz)
      rows.push_back({p.heel_rad * kDegPerRad * r.heel_direction,  // both in the direction of the heel
                      p.status == hull::EquilibriumStatus::converged ? p.gz_m * r.heel_direction : kNaN});
    const std::string data = plot::write_csv(b.dir, id, "heel_deg_in_heel_direction,gz_m", rows);
    const double te = std::abs(e.attitude.heel_rad) * kDegPerRad,
                 tv = r.theta_v_rad * kDegPerRad * r.heel_direction;
    const double tmax = r.heel_at_gz_max_rad * kDegPerRad * r.heel_direction;
    const std::string body = fmt::format(
        "set title '{}'\nset xlabel 'heel (deg, in the direction of the equilibrium heel)'\nset ylabel 'GZ "
        "(m)'\n"
        "set xzeroaxis lt -1\n"
        "set arrow 1 from {:.5f}, graph 0 to {:.5f}, graph 1 nohead dt 2 lc rgb '#1f77b4'\n"
        "set label 1 'θ_e {:.1f}°' at {:.5f}, graph 0.92 offset 0.5,0 front\n"
        "set arrow 2 from {:.5f}, graph 0 to {:.5f}, graph 1 nohead dt 2 lc rgb '#d62728'\n"
        "set label 2 'θ_v {:.1f}°' at {:.5f}, graph 0.80 right offset -0.5,0 front\nset key bottom center\n"
        "set object 1 circle at {:.5f},{:.6f} size char 0.6 fc rgb '#d62728' fs solid front\n"
        "set label 3 sprintf('GZ_{{max}} %.3f m', {:.6f}) at {:.5f},{:.6f} offset -3,1.2 front\n"
        "plot '{}' using 1:($1>={:.5f} && $1<={:.5f} && $2>0 ? $2 : 1/0) skip 1 with filledcurves y=0 "
        "fc rgb '#c6dbef' title 'range {:.1f}°', '{}' using 1:2 skip 1 with lines ls 1 title 'GZ'\n",
        gp_text(title), te, te, te, te, tv, tv, tv, tv, tmax, r.gz_max_m, r.gz_max_m, tmax, r.gz_max_m, data,
        te, tv, r.range_rad * kDegPerRad, data);
    figures_html +=
        b.figure_html(id, title,
                      fmt::format("{}: heel {:.2f}°, GM {:.3f} m, GZ<sub>max</sub> {:.3f} m, range {:.1f}°.",
                                  compartments::to_string(r.status), e.attitude.heel_rad * kDegPerRad, e.gm_m,
                                  r.gz_max_m, r.range_rad * kDegPerRad),
                      560, 340, body, data);
    rows_html.push_back(
        {html_escape(dc.name), html_escape(names),
         r.status == compartments::DamageStatus::survives
             ? "survives"
             : "<span class=\"fail\">" + std::string(compartments::to_string(r.status)) + "</span>",
         num(e.waterplane.draft_m, 3), num(e.attitude.heel_rad * kDegPerRad, 2), num(e.waterplane.trim_m, 3),
         num(e.gm_m, 3), num(r.gz_max_m, 3), num(r.range_rad * kDegPerRad, 1),
         num(r.theta_v_rad * r.heel_direction * kDegPerRad, 1) +
             (r.theta_v_by_opening ? " (" + html_escape(r.theta_v_opening) + ")" : "")});
    j.update({{"draft_m", e.waterplane.draft_m},
              {"heel_deg", e.attitude.heel_rad * kDegPerRad},
              {"trim_m", e.waterplane.trim_m},
              {"gm_m", e.gm_m},
              {"gm_added_weight_m", r.gm_added_weight_m},
              {"gz_max_m", r.gz_max_m},
              {"range_deg", r.range_rad * kDegPerRad},
              {"theta_v_deg", r.theta_v_rad * kDegPerRad}});
    jd.push_back(j);
  }
  b.table({"case", "breached", "status", "draft (m)", "heel (deg)", "trim (m)", "GM (m)", "GZmax (m)",
           "range (deg)", "θv (deg)"},
          rows_html);
  b.html += "<div class=\"grid\">\n" + figures_html + "</div>\n</section>\n";
  b.doc["damage"] = {{"loadcase", lc.name}, {"cases", jd}};
}

// ---- probabilistic index ----------------------------------------------------------------------------------

void index(Builder& b) {
  const Ship& s = b.ship;
  b.html += "<section id=\"index\"><h2>Probabilistic damage stability (SOLAS II-1 Part B-1)</h2>\n";
  if (!s.subdivision) {
    b.note("The ship file has no subdivision: section: no index.");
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
  const auto r = subdivision_index(s);
  if (r.status != regulations::IndexStatus::computed) {
    b.note("No SOLAS index: " + r.message + ".");
    b.doc["index"] = {{"status", regulations::to_string(r.status)}, {"message", r.message}};
    b.html += "</section>\n";
    return;
  }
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
      plot::write_csv(b.dir, "index_zone_groups", "centre_zone,zones,first_zone,last_zone,s,ps,p", tri);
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
  const std::string bdata = plot::write_csv(b.dir, "index_summary", "bar,index,required", bars);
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
    cases.push_back({static_cast<double>(d), static_cast<double>(gc.first_zone),
                     static_cast<double>(gc.last_zone), static_cast<double>(side),
                     static_cast<double>(gc.barrier), gc.b_m, gc.p, gc.r, cr.v, cr.s, cr.contribution,
                     cr.theta_e_deg, cr.gz_max_m, cr.range_deg});
    std::string names;
    for (std::size_t c : gc.compartments) names += (names.empty() ? "" : ", ") + s.compartments[c].name;
    case_rows += fmt::format(
        "<tr><td>{}</td><td>{}–{}</td><td>{}</td><td>{}</td><td>{:.3f}</td><td>{:.6f}</td><td>{:.4f}</td>"
        "<td>{:.4f}</td><td>{:.6f}</td><td>{:.2f}</td><td>{}{:.3f}</td><td>{}{:.1f}</td><td>{}</td></tr>\n",
        io::draught_name(cr.draught), gc.first_zone, gc.last_zone, side_name[side], gc.barrier, gc.b_m, gc.p,
        cr.v, cr.s, cr.contribution, cr.theta_e_deg, cr.gz_stopped_at_targets ? "≥ " : "", cr.gz_max_m,
        cr.gz_stopped_at_targets ? "≥ " : "", cr.range_deg, html_escape(names));
  }
  const std::string cdata = plot::write_csv(
      b.dir, "index_cases",
      "draught(0=ds;1=dp;2=dl),first_zone,last_zone,side(0=port;1=starboard;2=both),barrier,b_m,p,r,v,s,"
      "contribution,theta_e_deg,gz_max_m,range_deg",
      cases);
  b.html += fmt::format(
      "<details><summary>Every damage case ({} rows: zone group, side, barrier, p, v, s and p·s at each "
      "draught; "
      "<a href=\"{}\">CSV</a>)</summary>\n<table><thead><tr><th>draught</th><th>zones</th><th>side</th>"
      "<th>barrier</th><th>b (m)</th><th>p</th><th>v</th><th>s</th><th>contribution</th><th>θe (deg)</th>"
      "<th>GZmax (m)</th><th>range "
      "(deg)</th><th>breached</th></tr></thead><tbody>\n{}</tbody></table></details>\n",
      r.results.size(), cdata, case_rows);
  b.html += "</section>\n";
}

// ---- γ radial plot ----------------------------------------------------------------------------------------

void gamma_radial(Builder& b, double omega_e, const dynamics::GmTable& t) {
  const Ship& s = b.ship;
  b.html += "<section id=\"gamma\"><h2>Parametric excitation added by damage</h2>\n";
  if (s.damage_cases.empty()) {
    b.note("No damage cases: no γ.");
    b.html += "</section>\n";
    return;
  }
  b.progress("γ per load case and damage case");
  std::vector<double> alpha(t.loadcases.size(), kNaN);
  for (std::size_t l = 0; l < t.loadcases.size(); ++l) {
    if (b.opt.alpha) {
      alpha[l] = *b.opt.alpha;
    } else {
      const double wm = natural_roll_frequency(s, s.loadcase(t.loadcases[l]));
      alpha[l] = std::isfinite(wm) && std::isfinite(omega_e) ? (wm / omega_e) * (wm / omega_e) : kNaN;
    }
  }
  const std::size_t n = t.rows.size();
  std::vector<std::vector<double>> rows;
  json jg = json::array();
  for (std::size_t k = 0; k <= n; ++k) {  // closed curves: the first case again at 360°
    const std::size_t i = k % n;
    std::vector<double> row = {360.0 * static_cast<double>(k) / static_cast<double>(n)};
    for (std::size_t l = 0; l < t.loadcases.size(); ++l) {
      const double gd = t.rows[i].gm_m[l], gi = t.intact_gm_m[l];
      row.push_back(std::isfinite(gd) && std::isfinite(gi) && gi > 0
                        ? dynamics::gamma_from_gm(alpha[l], gi, gd)
                        : kNaN);
    }
    rows.push_back(row);
  }
  for (std::size_t l = 0; l < t.loadcases.size(); ++l) {
    json row = json::array();
    for (std::size_t i = 0; i < n; ++i) row.push_back(jnum(rows[i][l + 1]));
    jg.push_back({{"loadcase", t.loadcases[l]}, {"alpha", jnum(alpha[l])}, {"gamma", row}});
  }
  std::string header = "angle_deg";
  for (const auto& l : t.loadcases) header += "," + l;
  const std::string data = plot::write_csv(b.dir, "gamma_radial", header, rows);
  double rmax = 1e-3;
  for (const auto& r : rows)
    for (std::size_t l = 1; l < r.size(); ++l)
      if (std::isfinite(r[l])) rmax = std::max(rmax, r[l]);
  rmax *= 1.1;
  // Spoke labels placed by hand (x = r sin θ, y = r cos θ with θ clockwise from the top).
  std::string labels;
  for (std::size_t i = 0; i < n; ++i) {
    const double th = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);
    labels +=
        fmt::format("set label {} '{}' at {:.6g},{:.6g} center font ',9'\n", i + 1,
                    gp_text(t.rows[i].damage_case), 1.12 * rmax * std::sin(th), 1.12 * rmax * std::cos(th));
  }
  std::string plot = "plot ";
  for (std::size_t l = 0; l < t.loadcases.size(); ++l)
    plot += fmt::format("{}'{}' using 1:{} skip 1 with linespoints ls {} pt 7 ps 0.5 title '{}'",
                        l ? ", " : "", data, l + 2, l % 8 + 1, gp_text(t.loadcases[l]));
  b.figure(
      "gamma_radial", "γ per load case and damage case",
      fmt::format("γ = α·|GM<sub>intact</sub> − GM<sub>damaged</sub>|/GM<sub>intact</sub> ({} GM), {}; one "
                  "curve per load case, one spoke per damage case (the study's Fig. 9).",
                  to_string(b.opt.damaged_gm),
                  b.opt.alpha ? fmt::format("α = {:.4g}", *b.opt.alpha)
                              : fmt::format("α = (ω<sub>m</sub>/ω)² at ω = {:.4f} rad/s", omega_e)),
      760, 640,
      fmt::format("set polar\nset angles degrees\nset theta clockwise top\nunset xtics\nunset ytics\n"
                  "unset border\nset rrange [0:{0:.6g}]\nset xrange [-{1:.6g}:{1:.6g}]\nset yrange "
                  "[-{1:.6g}:{1:.6g}]\n"
                  "set grid polar {2:.6g} lc rgb '#cccccc'\nset rtics axis scale 0.5\nset size square\n"
                  "set key outside right\nset title 'γ per damage case'\n",
                  rmax, 1.25 * rmax, 360.0 / static_cast<double>(n)) +
          labels + plot + "\n",
      data);
  b.doc["gamma"] = jg;
  b.html += "</section>\n";
}

// ---- roll dynamics ---------------------------------------------------------------------------------------

void roll(Builder& b, double omega_e, const dynamics::GmTable& t) {
  const Ship& s = b.ship;
  b.html += "<section id=\"roll\"><h2>Roll dynamics</h2>\n";
  if (!s.roll) {
    b.note("The ship file has no roll: section (k_xx, damping): no roll dynamics.");
    b.html += "</section>\n";
    return;
  }
  const LoadCase& lc = damage_loadcase(s, b.opt);
  b.progress("roll model");
  dynamics::RollModel m;
  dynamics::GzFit fit;
  const double wm = natural_roll_frequency(s, lc);
  if (!std::isfinite(wm)) {
    b.note("Load case " + lc.name + " has no positive GM: no roll model.");
    b.html += "</section>\n";
    return;
  }
  try {
    m = roll_model_from_ship(s, lc, nullptr, wm, &fit);
  } catch (const InputError& e) {
    b.note(std::string("No roll model for load case ") + lc.name + ": " + e.what());
    b.html += "</section>\n";
    return;
  }
  // Beam-sea excitation at resonance, its amplitude set so that the linear response would be 15°.
  const double w0 = std::sqrt(m.c1);
  m.frequency = w0;
  m.forcing = 15.0 * kRadPerDeg * std::max(m.damping * w0, 1e-6);
  b.html += fmt::format(
      "<p>Load case {}: GZ fitted by an odd quintic keeping GM and the vanishing angle ({:.1f}°, rms {:.4f} "
      "m); "
      "ω<sub>0</sub> = {:.4f} rad/s, β = {:.4f} s⁻¹. Excitation P cos ωt at ω = ω<sub>0</sub> with P = "
      "{:.5f} "
      "s⁻² (a 15° linear response).</p>\n",
      html_escape(lc.name), fit.vanishing_angle_rad * kDegPerRad, fit.rms_error_m, w0, m.damping, m.frequency,
      m.forcing);
  json jr = {{"loadcase", lc.name},
             {"omega0_rad_s", w0},
             {"damping_per_s", m.damping},
             {"forcing", m.forcing},
             {"vanishing_angle_deg", fit.vanishing_angle_rad * kDegPerRad}};
  // Time history and phase portrait from rest.
  b.progress("roll time history");
  const auto hist = dynamics::simulate(m, {0.0, 0.0}, 40, 60);
  std::vector<std::vector<double>> rows;
  for (const auto& p : hist.points) rows.push_back({p.t, p.phi * kDegPerRad, p.rate * kDegPerRad});
  const std::string hd = plot::write_csv(b.dir, "roll_history", "t_s,phi_deg,rate_deg_per_s", rows);
  const std::string verdict = hist.capsized ? fmt::format("capsizes at t = {:.1f} s", hist.capsize_time)
                                            : "does not capsize in 40 periods";
  if (hist.capsized) b.notes.push_back("roll: " + verdict);
  jr["history_capsized"] = hist.capsized;
  // The same sea on the ship after the damage case that changes GM most (of those it survives).
  std::string dd, dname, dverdict;
  if (!s.damage_cases.empty()) {
    const compartments::DamageCase* worst = largest_gm_change_case(s, lc, b.opt.damaged_gm);
    if (worst) {
      dname = worst->name;
      try {
        dynamics::RollModel md = roll_model_from_ship(s, lc, worst, w0);
        md.frequency = m.frequency;
        md.forcing = m.forcing;
        const auto h2 = dynamics::simulate(md, {0.0, 0.0}, 40, 60);
        std::vector<std::vector<double>> r2;
        for (const auto& p : h2.points) r2.push_back({p.t, p.phi * kDegPerRad, p.rate * kDegPerRad});
        dd =
            plot::write_csv(b.dir, "roll_history_damaged", "t_s,phi_deg_from_equilibrium,rate_deg_per_s", r2);
        dverdict = h2.capsized ? fmt::format("after {} it capsizes at t = {:.1f} s", dname, h2.capsize_time)
                               : fmt::format("after {} it does not capsize", dname);
        if (h2.capsized) b.notes.push_back("roll: " + dverdict);
        jr["damaged_case"] = dname;
        jr["damaged_history_capsized"] = h2.capsized;
      } catch (const InputError& e) {
        dverdict = "after " + dname + " there is no roll model (" + e.what() + ")";
        b.notes.push_back("roll: " + dverdict);
      }
    }
  }
  const std::string damaged_plot =
      dd.empty() ? std::string()
                 : ", '" + dd + "' using 1:2 skip 1 with lines ls 2 title 'after " + gp_text(dname) + "'";
  const std::string damaged_phase =
      dd.empty() ? std::string()
                 : ", '" + dd + "' using 2:3 skip 1 with lines ls 2 title 'after " + gp_text(dname) + "'";
  b.figure("roll_history", "Roll time history",
           "From upright at rest, the same excitation intact and after the damage case that changes GM most; "
           "intact "
           "it " +
               verdict + (dverdict.empty() ? "" : "; " + dverdict) +
               " (the study's Fig. 4; after damage φ is measured from the equilibrium heel).",
           760, 360,
           "set title 'Roll from rest, excitation at resonance'\nset xlabel 't (s)'\nset ylabel 'φ (deg)'\n"
           "set key outside bottom center horizontal\nset offsets 0, 0, graph 0.05, graph 0.05\nplot '" +
               hd + "' using 1:2 skip 1 with lines ls 1 title 'intact'" + damaged_plot + "\n",
           hd);
  b.figure("roll_phase", "Phase portrait", "φ against φ' over the same histories (Figs. 5–6).", 520, 480,
           "set title 'Phase portrait'\nset xlabel 'φ (deg)'\nset ylabel 'dφ/dt (deg/s)'\n"
           "set key outside bottom center horizontal\nplot '" +
               hd + "' using 2:3 skip 1 with lines ls 4 title 'intact'" + damaged_phase + "\n",
           hd);
  // Poincaré map.
  b.progress("Poincaré map");
  const auto pts = dynamics::poincare(m, {0.0, 0.0}, 60, 300);
  rows.clear();
  for (const auto& p : pts) rows.push_back({p.phi * kDegPerRad, p.rate * kDegPerRad});
  const std::string pd = plot::write_csv(b.dir, "poincare", "phi_deg,rate_deg_per_s", rows);
  const int period = dynamics::detect_period(pts, 16, 1e-6);
  jr["poincare_period"] = period;
  b.figure(
      "poincare", "Poincaré map",
      fmt::format("The state once per excitation period after 60 periods of transient: {} (Figs. 11–12).",
                  pts.size() < 300 ? std::string("the ship capsizes")
                  : period > 0     ? fmt::format("period-{} motion", period)
                                   : std::string("no period up to 16 (quasi-periodic or chaotic)")),
      520, 480,
      "set title 'Poincaré map'\nset xlabel 'φ (deg)'\nset ylabel 'dφ/dt (deg/s)'\nplot '" + pd +
          "' using 1:2 skip 1 with points pt 7 ps 0.5 lc rgb '#d62728'\n",
      pd);
  // Ince–Strutt chart in ship terms with the operating points of every load and damage case.
  b.progress("Ince–Strutt chart");
  dynamics::ChartGrid g;
  g.ship_terms = true;
  g.zeta = s.roll->zeta.value_or(0.05);
  g.alpha_min = 0.4;
  g.alpha_max = 3.0;
  g.alpha_points = 131;
  g.gamma_min = 0.0;
  g.gamma_max = 1.0;
  g.gamma_points = 101;
  const auto chart = dynamics::ince_strutt_chart(g);
  rows.clear();
  for (int j = 0; j < g.gamma_points; ++j)
    for (int i = 0; i < g.alpha_points; ++i) rows.push_back({chart.alpha(i), chart.gamma(j), chart.at(i, j)});
  const std::string cd = plot::write_csv(b.dir, "ince_strutt", "omega_ratio,gm_ratio,max_modulus", rows);
  std::vector<std::vector<double>> op;
  if (!s.damage_cases.empty()) {
    for (std::size_t l = 0; l < t.loadcases.size(); ++l) {
      const double w = natural_roll_frequency(s, s.loadcase(t.loadcases[l]));
      for (const auto& r : t.rows)
        if (std::isfinite(r.gm_m[l]) && t.intact_gm_m[l] > 0)
          op.push_back({omega_e / w, std::abs(r.gm_m[l] - t.intact_gm_m[l]) / t.intact_gm_m[l]});
    }
  }
  const std::string od = plot::write_csv(b.dir, "operating_points", "omega_ratio,gm_ratio", op);
  b.figure(
      "ince_strutt", "Ince–Strutt chart with the operating points",
      fmt::format(
          "Largest Floquet multiplier |ρ| of φ'' + μφ' + (α + γ cos τ)φ = 0 in ship terms (ζ = {:.3f}); "
          "|ρ| &gt; 1 (dark) is parametric roll. Points: each load case × damage case at ω = {:.4f} rad/s, "
          "GM<sub>a</sub>/GM<sub>m</sub> = |ΔGM|/GM.",
          g.zeta, omega_e),
      760, 520,
      "set title 'max |ρ| (white: decaying, dark: parametric roll)'\nset xlabel 'ω/ω_m'\n"
      "set ylabel 'GM_a/GM_m'\nset xrange [0.4:3]\nset yrange [0:1]\nset cbrange [0:2]\n"
      "set palette defined (0 '#ffffff', 0.999 '#deebf7', 1.0 '#fdae6b', 2 '#7f2704')\n"
      "plot '" +
          cd + "' using 1:2:3 skip 1 with image, '" + od +
          "' using 1:2 skip 1 with points pt 7 ps 0.7 lc rgb '#08519c' title 'operating points'\n",
      cd);
  // Safe basin and integrity curve.
  b.progress("safe basin");
  dynamics::BasinGrid bg;
  const double a = m.capsize_angle < 10 ? m.capsize_angle : fit.vanishing_angle_rad;
  bg.phi_min = -a;
  bg.phi_max = a;
  bg.rate_min = -a * w0;
  bg.rate_max = a * w0;
  bg.phi_points = 101;
  bg.rate_points = 101;
  bg.periods = 16;
  const auto basin = dynamics::safe_basin(m, bg);
  rows.clear();
  for (int j = 0; j < bg.rate_points; ++j)
    for (int i = 0; i < bg.phi_points; ++i) {
      const double phi = bg.phi_min + (bg.phi_max - bg.phi_min) * i / (bg.phi_points - 1);
      const double rate = bg.rate_min + (bg.rate_max - bg.rate_min) * j / (bg.rate_points - 1);
      rows.push_back({phi * kDegPerRad, rate * kDegPerRad,
                      static_cast<double>(basin.safe[static_cast<std::size_t>(j) * bg.phi_points + i])});
    }
  const std::string sd = plot::write_csv(b.dir, "safe_basin", "phi0_deg,rate0_deg_per_s,safe", rows);
  jr["safe_fraction"] = basin.safe_fraction;
  b.figure(
      "safe_basin", "Safe basin",
      fmt::format("Initial conditions that do not capsize within 16 periods (blue): {:.1f} % of the grid.",
                  100 * basin.safe_fraction),
      560, 480,
      "set title 'Safe basin'\nset xlabel 'φ_0 (deg)'\nset ylabel 'dφ_0/dt (deg/s)'\nunset colorbox\n"
      "set palette defined (0 '#fee0d2', 1 '#3182bd')\nset cbrange [0:1]\nplot '" +
          sd + "' using 1:2:3 skip 1 with image\n",
      sd);
  b.progress("integrity curve");
  dynamics::BasinGrid ig = bg;
  ig.phi_points = 41;
  ig.rate_points = 41;
  std::vector<double> forcings;
  for (int k = 0; k <= 12; ++k) forcings.push_back(m.forcing * 3.0 * k / 12.0);
  const auto curve = dynamics::integrity_curve(m, ig, forcings);
  rows.clear();
  for (const auto& p : curve) rows.push_back({p.forcing, p.integrity});
  const std::string id = plot::write_csv(b.dir, "integrity", "forcing,integrity", rows);
  b.figure(
      "integrity", "Integrity curve",
      "Safe fraction of the basin against the excitation amplitude, relative to the unforced basin (GIM).",
      560, 400,
      fmt::format(
          "set title 'Integrity'\nset xlabel 'P (s^{{-2}})'\nset ylabel 'integrity'\nset yrange [0:1.05]\n"
          "set arrow 1 from {0:.6f}, graph 0 to {0:.6f}, graph 1 nohead dt 2 lc rgb '#888888'\n"
          "plot '{1}' using 1:2 skip 1 with linespoints ls 2 pt 7\n",
          m.forcing, id),
      id);
  b.doc["roll"] = jr;
  b.html += "</section>\n";
}

const char* kStyle =
    R"(body{font-family:'DejaVu Sans',Arial,sans-serif;margin:2em auto;max-width:1200px;color:#222}
h1{font-size:1.6em}h2{border-bottom:2px solid #4a90d9;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:1em 0;font-size:.92em}th,td{border:1px solid #ccc;padding:.25em .6em;text-align:right}
th{background:#eef3fa}td:first-child,th:first-child{text-align:left}figure{margin:1em 0}
figure img{max-width:100%;height:auto;border:1px solid #eee}figcaption{font-size:.9em;color:#444;max-width:900px}
.grid{display:grid;grid-template-columns:repeat(auto-fill,minmax(540px,1fr));gap:.5em}
.pass{color:#1a7f37;font-weight:bold}.fail{color:#b00020;font-weight:bold}.note{color:#b00020}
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
  Builder b{ship, options, dir, {}, {}, {}, json::object(), 0, 0};
  // The steps the sections report: particulars, each load case, each damage case, the index, γ, and the six
  // of the roll section (a section that stops early leaves the count short: the last call completes it).
  b.steps = 1 + static_cast<int>(ship.loadcases.size()) + static_cast<int>(ship.damage_cases.size()) +
            (ship.subdivision && options.index ? 1 : 0) + (ship.damage_cases.empty() ? 0 : 1) +
            (ship.roll ? 6 : 0);
  // The encounter frequency: given, or twice the natural roll frequency of the damage load case.
  double omega_e = options.omega_rad_s.value_or(kNaN);
  if (!options.omega_rad_s && ship.roll && !ship.loadcases.empty())
    omega_e = 2.0 * natural_roll_frequency(ship, damage_loadcase(ship, options));
  b.doc["ship"] = ship.info.name;
  b.doc["source"] = ship.source_path;
  b.doc["encounter_frequency_rad_s"] = jnum(omega_e);
  particulars(b);
  intact(b);
  damage(b);
  index(b);
  // GM after every damage case in every load case, once: for the γ plot and the Mathieu operating points.
  const dynamics::GmTable gm =
      ship.damage_cases.empty() ? dynamics::GmTable{} : damage_gm_table(ship, options.damaged_gm);
  gamma_radial(b, omega_e, gm);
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
      "<a href=\"#roll\">roll</a></nav>\n";
  if (!b.notes.empty()) {
    std::string notes = "<div class=\"notes\"><h2>Findings to note</h2><ul>";
    for (const auto& n : b.notes) notes += "<li class=\"note\">" + html_escape(n) + "</li>";
    page += plot::sanitize_html(notes + "</ul></div>\n");
  }
  // The one place text reaches the page: whatever a section forgot to escape is escaped here.
  page += plot::sanitize_html(b.html) + kCheck + "\n</body></html>\n";
  ReportResult out;
  out.html_path = (dir / "report.html").string();
  out.json_path = (dir / "report.json").string();
  std::ofstream(out.html_path) << page;
  std::ofstream(out.json_path) << b.doc.dump(2) << "\n";
  out.figures = b.figures;
  out.notes = b.notes;
  return out;
}

}  // namespace floodline::report
