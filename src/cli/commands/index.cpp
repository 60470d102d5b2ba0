// floodline index SHIP [--edition 2009|2020] [--threads N] [--full-curves]: the attained subdivision index
// against R.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"

namespace floodline::cli {
namespace {

struct IndexOptions {
  std::string ship, edition;
  int threads = 0;
  bool full_curves = false;
  OutputFlags out;
  ProgressFlags progress;
};

int run(const IndexOptions& o) {
  std::optional<regulations::Edition> ed;
  if (o.edition == "2009")
    ed = regulations::Edition::solas2009;
  else if (o.edition == "2020")
    ed = regulations::Edition::solas2020;
  else if (!o.edition.empty())
    throw InputError("--edition " + o.edition, "unknown edition", "use 2009 or 2020");
  check_threads(o.threads);
  const engine::Ship ship = load_ship(o.ship);
  regulations::IndexOptions io_options;
  io_options.threads = o.threads;
  io_options.stop_gz_curves_at_targets = !o.full_curves;
  ProgressBar bar(o.out.json || o.out.csv, o.progress);
  io_options.progress = bar.callback();
  const regulations::IndexResult r = engine::subdivision_index(ship, ed, io_options);
  bar.finish(fmt::format("index: {} flooding calculations", r.evaluations));
  if (r.status != regulations::IndexStatus::computed) {
    // interfaces.md: exit 3, a computation that has no answer.
    if (o.out.json)
      std::cout << json{{"ship", ship.info.name},
                        {"status", regulations::to_string(r.status)},
                        {"message", r.message}}
                       .dump(2)
                << "\n";
    std::cerr << "floodline: no index: " << r.message << "\n";
    return kExitNoAnswer;
  }
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  if (o.out.json) {
    const bool y2020 = engine::subdivision_data(ship, ed).edition == regulations::Edition::solas2020;
    json doc = io::index_json(ship, r, y2020 ? "2020" : "2009");
    io::add_ship_notes(doc, ship, r.warnings);
    std::cout << doc.dump(2) << "\n";
  } else if (o.out.csv) {
    std::cout << io::index_csv(ship, r);
  } else {
    fmt::print("{} — SOLAS II-1 Part B-1 subdivision index\n\n", ship.info.name);
    fmt::print("{:<8} {:<10} {:>9} {:>9} {:>9}  {:>10} {:>10}\n", "draught", "loadcase", "d m", "A_c",
               "floor", "cases", "");
    for (const auto& p : r.partial)
      fmt::print("{:<8} {:<10} {:9.3f} {:9.5f} {:9.5f}  {:>10}\n", io::draught_name(p.draught), p.loadcase,
                 p.draft_m, p.index, p.floor, p.index >= p.floor ? "ok" : "BELOW");
    fmt::print("\nA = {:.5f}   R = {:.5f}   {}\n", r.attained_index, r.required_index,
               r.passes ? "PASSES" : "FAILS");
    if (!r.reason.empty()) fmt::print("  {}\n", r.reason);
    fmt::print("{} damage cases, {} flooding calculations\n\n", r.cases.size(), r.evaluations);
    fmt::print(
        "Columns: p the probability of the damage (Reg. 7-1); s = Σ (v_m − v_m-1)·s_min,m over the case's\n"
        "vertical levels (Reg. 7-2.6; one level: s = s_min); A term = w·p·s, what the case adds to A_c (w = "
        "½\n"
        "where port and starboard are averaged, else 1); θe, GZmax and range are those of the set that "
        "governs\n"
        "the first level. A case whose vertical levels change s (a level with s_min < 1), or whose "
        "governing\n"
        "set is not the listed compartments, has a line per level: H, v, s_min and the set that governs it.\n"
        "GZ curves stop once s can no longer change: GZ positive over the range target (16°, 20° for a\n"
        "2020 ro-ro passenger case) and up to the GZmax target (0.12 m, 0.20 m; on a passenger ship also "
        "the\n"
        "GZmax from which s_mom = 1). GZmax and range marked ≥ are at least the value shown\n"
        "(--full-curves: every curve in full).\n\n");
    std::size_t names_width = 12;
    for (const auto& c : r.results)
      names_width = std::max(names_width, io::names_text(ship, r.cases[c.case_index].compartments).size());
    names_width = std::min<std::size_t>(names_width, 40);  // longer lists push the status right
    fmt::print("{:<3} {:>7} {:>10} {:>3} {:>7} {:>10} {:>8} {:>10} {:>7} {:>8} {:>7}  {:<{}}  {}\n", "d",
               "zones", "side", "k", "b m", "p", "s", "A term", "θe °", "GZmax m", "range °", "compartments",
               names_width, "status");
    for (const auto& c : r.results) {
      const regulations::GeneratedCase& g = r.cases[c.case_index];
      const bool floats = compartments::has_gz_figures(c.status);
      const char* at_least = c.gz_stopped_at_targets ? "≥" : " ";
      fmt::print("{:<3} {:>7} {:>10} {:>3} {:7.3f} {:10.7f} {:8.5f} {:10.7f} {:>7} {:>8} {:>7}  {:<{}}  {}\n",
                 io::draught_name(c.draught), io::zone_text(g), regulations::to_string(g.side), g.barrier,
                 g.b_m, g.p, c.s, c.contribution, floats ? fmt::format("{:.2f}", c.theta_e_deg) : "-",
                 floats ? fmt::format("{}{:.4f}", at_least, c.gz_max_m) : "-",
                 floats ? fmt::format("{}{:.2f}", at_least, c.range_deg) : "-",
                 io::names_text(ship, g.compartments), names_width, io::case_verdict(c));
      // The levels are shown where they change something: a level with s_min < 1, or a case whose top
      // level is governed by another set than its listed compartments.
      const bool any_below =
          std::any_of(c.levels.begin(), c.levels.end(), [](const auto& l) { return l.s_min < 1.0; });
      const bool own_set = c.levels.back().governing == g.compartments;
      if (own_set && (c.levels.size() == 1 || !any_below)) continue;
      for (const auto& l : c.levels)
        fmt::print("{:>14} H {:>8} m  v {:6.4f}  s_min {:7.5f}  governed by {}\n", "level",
                   std::isfinite(l.h_m) ? fmt::format("{:.3f}", l.h_m) : "top", l.v, l.s_min,
                   l.governing.empty() ? std::string("nothing flooded") : io::names_text(ship, l.governing));
    }
    if (const auto note = io::index_deck_note(r)) fmt::print("\n{}\n", *note);
  }
  return kExitOk;
}

}  // namespace

void add_index(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<IndexOptions>();
  auto* cmd = app.add_subcommand("index", "attained subdivision index A against the required R");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("--edition", o->edition, "2009 (default, or the ship file's) or 2020");
  cmd->add_option("--threads", o->threads,
                  "worker threads (0 = every core); the result does not depend on it");
  cmd->add_flag("--full-curves", o->full_curves,
                "run every GZ curve to its end, for the per-case GZmax and range in full (s and A are the "
                "same; slower)");
  add_json_flag(cmd, o->out);
  add_csv_flag(cmd, o->out, "per-case CSV on stdout");
  add_progress_flags(cmd, o->progress);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
