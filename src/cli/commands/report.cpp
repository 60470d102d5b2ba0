// floodline report SHIP -o DIR: the self-contained HTML report with its figures and data.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "../common.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/report/report.hpp"

namespace floodline::cli {
namespace {

struct ReportCommandOptions {
  std::string ship, dir, damage_loadcase, which = "lost_buoyancy";
  bool no_index = false, full_curves = false, force = false;
  double omega = 0.0, alpha = 0.0;
  OutputFlags out;
  ProgressFlags progress;
};

int run(const ReportCommandOptions& o) {
  const engine::Ship ship = load_ship(o.ship);
  report::ReportOptions ro;
  ro.output_dir = o.dir;
  ro.overwrite = o.force;
  ro.damage_loadcase = o.damage_loadcase;
  ro.index = !o.no_index;
  ro.full_gz_curves = o.full_curves;
  if (o.omega > 0) ro.omega_rad_s = o.omega;
  if (o.alpha > 0) ro.alpha = o.alpha;
  ro.damaged_gm = engine::parse_damaged_gm(o.which, "--gm " + o.which);
  ProgressBar bar(o.out.json, o.progress);
  ro.progress = bar.callback();
  report::ReportResult r;
  try {
    r = report::write_report(ship, ro);
  } catch (const report::ReportFolderInUse& e) {
    throw InputError("-o " + o.dir, e.problem(), "give a new or empty folder, or add --force");
  }
  bar.finish("report: " + std::to_string(r.figures.size()) + " figures");
  if (o.out.json) {
    json j;
    j["html"] = r.html_path;
    j["json"] = r.json_path;
    json f = json::array();
    for (const auto& x : r.figures) f.push_back({{"id", x.id}, {"title", x.title}, {"svg", x.svg_file}});
    j["figures"] = f;
    j["notes"] = r.notes;
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  fmt::print("report: {}\n{} figures, data in {}/data, figures in {}/figures\n", r.html_path,
             r.figures.size(), o.dir, o.dir);
  for (const auto& n : r.notes) fmt::print("note: {}\n", n);
  return kExitOk;
}

}  // namespace

void add_report(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<ReportCommandOptions>();
  auto* cmd = app.add_subcommand("report", "self-contained HTML report with SVG figures and CSV/JSON data");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("-o,--output", o->dir, "folder to write report.html, report.json, figures/, data/")
      ->required();
  cmd->add_option("--damage-loadcase", o->damage_loadcase,
                  "load case of the damage curves and the roll model (default: ds)");
  cmd->add_flag("--no-index", o->no_index, "skip the SOLAS index");
  cmd->add_flag(
      "--full-curves", o->full_curves,
      "run the index's GZ curves in full, for the per-case GZmax and range (as index --full-curves)");
  cmd->add_flag("--force", o->force, "write into a non-empty folder that holds no previous report");
  cmd->add_option("--omega", o->omega,
                  "encounter frequency, rad/s (default: twice the natural roll frequency)");
  cmd->add_option("--alpha", o->alpha, "α for the γ radial plot (default: (ω_m/ω)² per load case)");
  cmd->add_option("--gm", o->which, "damaged GM for γ: lost_buoyancy, intact_displacement, added_weight")
      ->capture_default_str();
  add_json_flag(cmd, o->out);
  add_progress_flags(cmd, o->progress);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
