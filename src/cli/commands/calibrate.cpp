// floodline calibrate SHIP PLAN [-o FILE] [--evaluate]: fit compartment bounds and tank fills to target GMs.
#include <fmt/format.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>

#include "../common.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/calibration.hpp"
#include "floodline/io/calibration_plan.hpp"

namespace floodline::cli {
namespace {

struct CalibrateOptions {
  std::string ship, plan, output;
  bool evaluate_only = false;
  OutputFlags out;
};

int run(const CalibrateOptions& o) {
  const engine::Ship ship = load_ship(o.ship);
  const engine::CalibrationPlan plan = io::read_calibration_plan(o.plan, ship);
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto outcome =
      engine::run_calibration_plan(ship, plan, o.evaluate_only, [&](const engine::GroupOutcome& g) {
        std::cerr << fmt::format("{}sweep {} {:<14} {:>5} evaluations, Σw·r² = {:.3e} ({})", tty ? "\r" : "",
                                 g.sweep, g.name, g.evaluations, g.weighted_sum_of_squares,
                                 engine::to_string(g.status))
                  << (tty ? "   " : "\n") << std::flush;
      });
  if (tty && !o.evaluate_only) std::cerr << "\n";
  json j;
  j["ship"] = o.ship;
  j["plan"] = o.plan;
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
  if (!o.output.empty()) {
    std::ofstream f(o.output);
    if (!f.good()) throw InputError(o.output, "cannot write the result", "check the folder exists");
    f << j.dump(2) << "\n";
  }
  if (o.out.json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  fmt::print("{:<16}{:<18}{:>10}{:>10}{:>10}\n", "group", "target", "value", "computed", "residual");
  for (const auto& t : outcome.targets)
    fmt::print("{:<16}{:<18}{:>10.3f}{:>10.4f}{:>+10.4f}\n", t.group, t.name, t.value, t.computed,
               t.computed - t.value);
  fmt::print("{} targets: mean |residual| {:.4f}, max {:.4f}\n", outcome.targets.size(), mean_abs, max_abs);
  return kExitOk;
}

}  // namespace

void add_calibrate(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<CalibrateOptions>();
  auto* cmd = app.add_subcommand(
      "calibrate",
      "fit compartment bounds and tank fills to target GMs (bounded least squares, NLopt BOBYQA)");
  cmd->add_option("ship", o->ship, "ship file (YAML)")->required();
  cmd->add_option("plan", o->plan, "calibration plan (YAML, docs/calibration.md)")->required();
  cmd->add_option("-o,--output", o->output, "write the fitted parameters and residuals (JSON) here");
  cmd->add_flag("--evaluate", o->evaluate_only, "only compute the targets on the ship as it is");
  add_json_flag(cmd, o->out);
  commands.push_back({cmd, &o->out, [o] { return run(*o); }});
}

}  // namespace floodline::cli
