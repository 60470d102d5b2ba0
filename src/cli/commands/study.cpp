// floodline study SHIP STUDY.yaml [--json|--csv] [-o DIR]: the attained index of every variant of a sweep.
// floodline optimise SHIP STUDY.yaml [--write BEST.yaml]: the best variant by NLopt (COBYLA / BOBYQA).
// Under mpirun (or srun) the sweep's points are split over the ranks in contiguous blocks and gathered on
// rank 0, which alone prints: the output is the same as a single process's (docs/studies.md).
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "../common.hpp"
#include "../mpi_session.hpp"
#include "floodline/base/error.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/engine/study.hpp"
#include "floodline/io/ship_file.hpp"
#include "floodline/io/study_file.hpp"
#include "floodline/report/study_page.hpp"

namespace floodline::cli {
namespace {

namespace fs = std::filesystem;

struct StudyOptions {
  std::string ship, study, out_dir, write;
  int threads = 0;
  bool no_times = false;
  OutputFlags out;
  ProgressFlags progress;
};

json point_json(const engine::Study& st, const engine::StudyPoint& p, const engine::StudyPoint* base,
                bool times) {
  json j;
  json params = json::object();
  for (std::size_t k = 0; k < st.parameters.size(); ++k) params[st.parameters[k].name] = p.values[k];
  j["parameters"] = params;
  if (!p.valid) {
    j["status"] = "invalid";
    j["message"] = p.message;
  } else if (p.status != regulations::IndexStatus::computed) {
    j["status"] = regulations::to_string(p.status);
    j["message"] = p.message;
  } else {
    j["status"] = "computed";
    j["attained_index"] = p.attained_index;
    j["required_index"] = p.required_index;
    j["partial_indices"] = {{"ds", p.partial[0]}, {"dp", p.partial[1]}, {"dl", p.partial[2]}};
    j["passes"] = p.passes;
    if (!p.reason.empty()) j["reason"] = p.reason;
    if (base && base->valid && base->status == regulations::IndexStatus::computed)
      j["change"] = {{"attained_index", p.attained_index - base->attained_index},
                     {"ds", p.partial[0] - base->partial[0]},
                     {"dp", p.partial[1] - base->partial[1]},
                     {"dl", p.partial[2] - base->partial[2]}};
    j["flooding_calculations"] = p.evaluations;
  }
  if (times) {
    j["seconds"] = p.seconds;
    j["flooding_calculations_reused"] = p.evaluations_reused;
  }
  return j;
}

std::string csv_text(const engine::Study& st, const std::vector<engine::StudyPoint>& points,
                     const engine::StudyPoint& base, bool times) {
  std::string s = "point";
  for (const auto& p : st.parameters) s += "," + p.name;
  s += ",status,attained_index,required_index,ds,dp,dl,change_attained_index,change_ds,change_dp,change_dl,"
       "passes";
  if (times) s += ",seconds,reused";
  s += "\n";
  auto row = [&](const std::string& name, const engine::StudyPoint& p) {
    s += name;
    for (double v : p.values) s += fmt::format(",{:.17g}", v);
    const bool ok = p.valid && p.status == regulations::IndexStatus::computed;
    s += std::string(",") + (!p.valid ? "invalid" : regulations::to_string(p.status));
    if (ok) {
      s += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", p.attained_index, p.required_index,
                       p.partial[0], p.partial[1], p.partial[2]);
      s += fmt::format(",{:.17g},{:.17g},{:.17g},{:.17g}", p.attained_index - base.attained_index,
                       p.partial[0] - base.partial[0], p.partial[1] - base.partial[1],
                       p.partial[2] - base.partial[2]);
      s += p.passes ? ",true" : ",false";
    } else {
      s += ",,,,,,,,,,";
    }
    if (times) s += fmt::format(",{:.3f},{}", p.seconds, p.evaluations_reused);
    s += "\n";
  };
  row("base", base);
  for (std::size_t k = 0; k < points.size(); ++k) row(std::to_string(k + 1), points[k]);
  return s;
}

void print_table(const engine::Study& st, const std::vector<engine::StudyPoint>& points,
                 const engine::StudyPoint& base, bool times) {
  std::string head = fmt::format("{:>6}", "point");
  for (const auto& p : st.parameters) head += fmt::format(" {:>10}", p.name);
  head += fmt::format(" {:>8} {:>9} {:>8} {:>8} {:>8} {:>8}  {:<6}", "A", "ΔA", "A_s", "A_p", "A_l", "R",
                      "passes");
  if (times) head += fmt::format(" {:>8} {:>7}", "s", "reused");
  fmt::print("{}\n", head);
  auto row = [&](const std::string& name, const engine::StudyPoint& p) {
    std::string line = fmt::format("{:>6}", name);
    for (double v : p.values) line += fmt::format(" {:10.3f}", v);
    if (!p.valid || p.status != regulations::IndexStatus::computed) {
      line += "  " + (p.valid ? std::string(regulations::to_string(p.status)) : "invalid") + ": " + p.message;
    } else {
      line += fmt::format(" {:8.5f} {:+9.5f} {:8.5f} {:8.5f} {:8.5f} {:8.5f}  {}", p.attained_index,
                          shown(p.attained_index - base.attained_index, 5), p.partial[0], p.partial[1],
                          p.partial[2], p.required_index, p.passes ? "yes   " : "no    ");
      if (times) line += fmt::format(" {:8.2f} {:>7}", p.seconds, p.evaluations_reused);
      while (!line.empty() && line.back() == ' ') line.pop_back();
    }
    fmt::print("{}\n", line);
  };
  row("base", base);
  for (std::size_t k = 0; k < points.size(); ++k) row(std::to_string(k + 1), points[k]);
}

// A point as exact text for the trip from a rank to rank 0 (JSON numbers keep every bit).
json to_wire(const engine::StudyPoint& p) {
  return {{"values", p.values},
          {"valid", p.valid},
          {"message", p.message},
          {"status", static_cast<int>(p.status)},
          {"a", p.attained_index},
          {"r", p.required_index},
          {"partial", {p.partial[0], p.partial[1], p.partial[2]}},
          {"floor", {p.floor[0], p.floor[1], p.floor[2]}},
          {"passes", p.passes},
          {"reason", p.reason},
          {"evaluations", p.evaluations},
          {"reused", p.evaluations_reused},
          {"seconds", p.seconds}};
}
engine::StudyPoint from_wire(const json& j) {
  engine::StudyPoint p;
  p.values = j.at("values").get<std::vector<double>>();
  p.valid = j.at("valid").get<bool>();
  p.message = j.at("message").get<std::string>();
  p.status = static_cast<regulations::IndexStatus>(j.at("status").get<int>());
  p.attained_index = j.at("a").get<double>();
  p.required_index = j.at("r").get<double>();
  for (int k = 0; k < 3; ++k) {
    p.partial[k] = j.at("partial")[static_cast<std::size_t>(k)].get<double>();
    p.floor[k] = j.at("floor")[static_cast<std::size_t>(k)].get<double>();
  }
  p.passes = j.at("passes").get<bool>();
  p.reason = j.at("reason").get<std::string>();
  p.evaluations = j.at("evaluations").get<int>();
  p.evaluations_reused = j.at("reused").get<int>();
  p.seconds = j.at("seconds").get<double>();
  return p;
}

void prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError("-o " + dir, "cannot create the output folder", "give a folder you can write to");
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p);
  f << text;
  if (!f) throw InputError(p.string(), "cannot write the file", "check the folder is writable");
}

// Every variant's geometry first: a parameter value that makes a compartment vanish, overlap or leave the
// hull is bad input, found before any index is computed (nothing is lost to it later). Each rank builds the
// variants of its own points [begin, end) (every rank carving all of a 10⁶-point sweep would cost more than
// its share of the indices), and the first bad point in point order is every rank's error: the slices are
// contiguous and in rank order, so that is the first error of the lowest rank that found one.
// The compartments carved here are kept in `carvings` for the evaluations that follow (as far as its bound
// allows), so a point's geometry is carved once, not once here and once for its index.
void check_variants(const MpiSession& mpi, const engine::Ship& ship, const engine::Study& st,
                    const std::vector<std::vector<double>>& values, std::size_t begin, std::size_t end,
                    engine::CarvingCache& carvings, int threads, const ProgressCallback& tell) {
  // This rank's first bad point: [where, problem, fix] for bad input, [what] for anything else (which must
  // not leave the other ranks waiting in the gather below); empty if every point builds.
  std::string error;
  for (std::size_t k = begin; k < end && error.empty(); ++k) {
    try {
      engine::apply_study(ship, st.parameters, values[k], st.keep, &carvings, threads);
      if (tell) tell({"study geometry", k - begin + 1, end - begin});
    } catch (const InputError& e) {
      if (mpi.size() == 1) throw;
      error = json::array({e.where(), e.problem(), e.fix()}).dump();
    } catch (const std::exception& e) {
      if (mpi.size() == 1) throw;
      error = json::array({e.what()}).dump();
    }
  }
  if (mpi.size() == 1) return;
  std::string first;
  for (const std::string& e : mpi.gather(error))
    if (first.empty()) first = e;
  first = mpi.broadcast(first);
  if (first.empty()) return;
  const json e = json::parse(first);
  if (e.size() != 3) throw std::runtime_error(e.at(0).get<std::string>());
  throw InputError(e.at(0).get<std::string>(), e.at(1).get<std::string>(), e.at(2).get<std::string>());
}

int run_study(const StudyOptions& o) {
  check_threads(o.threads);
  MpiSession mpi;
  const bool root = mpi.rank() == 0;
  const engine::Ship ship = root ? load_ship(o.ship) : io::load_ship(o.ship);
  const engine::Study st = io::read_study(o.study, ship, o.ship);
  if (!st.sweep)
    throw InputError(o.study, "the study has no `sweep:` section", "add one, or run floodline optimise");
  const std::vector<std::vector<double>> values = engine::sweep_points(st.parameters, *st.sweep);
  const std::size_t n = values.size();
  const std::size_t size = static_cast<std::size_t>(mpi.size());
  const std::size_t rank = static_cast<std::size_t>(mpi.rank());
  const std::size_t begin = n * rank / size,
                    end = n * (rank + 1) / size;  // contiguous: neighbours share work
  ProgressBar bar(o.out.json || o.out.csv || !root, o.progress);
  const ProgressCallback tell = bar.callback();
  engine::CarvingCache carvings;
  check_variants(mpi, ship, st, values, begin, end, carvings, o.threads, tell);

  regulations::FloodingCache cache;
  regulations::IndexOptions options;
  options.threads = o.threads;
  const engine::StudyPoint base = engine::evaluate_variant(
      ship, st.parameters, engine::base_values(st.parameters), st.keep, &cache, options, &carvings);
  std::vector<engine::StudyPoint> mine;
  for (std::size_t k = begin; k < end; ++k) {
    mine.push_back(
        engine::evaluate_variant(ship, st.parameters, values[k], st.keep, &cache, options, &carvings));
    if (tell) tell({"study points", k - begin + 1, end - begin});
  }
  std::vector<engine::StudyPoint> points;
  if (mpi.size() > 1) {
    json wire = json::array();
    for (const auto& p : mine) wire.push_back(to_wire(p));
    const std::vector<std::string> all = mpi.gather(wire.dump());
    if (!root) return kExitOk;
    for (const std::string& text : all)
      for (const auto& j : json::parse(text)) points.push_back(from_wire(j));
  } else {
    points = std::move(mine);
  }
  bar.finish(fmt::format("study: {} points, {} flooding calculations reused of {}", n, cache.hits(),
                         cache.hits() + cache.misses()));
  const bool times = !o.no_times;
  json doc;
  doc["ship"] = ship.info.name;
  doc["base"] = point_json(st, base, nullptr, times);
  doc["points"] = json::array();
  for (const auto& p : points) doc["points"].push_back(point_json(st, p, &base, times));
  json params = json::array();
  for (const auto& p : st.parameters)
    params.push_back({{"name", p.name},
                      {"kind", engine::to_string(p.kind)},
                      {"base_m", p.base_m},
                      {"range_m", {p.lower_m, p.upper_m}}});
  doc["parameters"] = params;
  if (!o.out_dir.empty()) {
    prepare_out_dir(o.out_dir);
    write_text(fs::path(o.out_dir) / "study.json", doc.dump(2) + "\n");
    write_text(fs::path(o.out_dir) / "study.csv", csv_text(st, points, base, times));
    report::write_study_page(o.out_dir, ship, st, base, points, nullptr);
    std::cerr << "floodline: study written to " << (fs::path(o.out_dir) / "study.html").string() << "\n";
  }
  if (o.out.json)
    std::cout << doc.dump(2) << "\n";
  else if (o.out.csv)
    std::cout << csv_text(st, points, base, times);
  else {
    fmt::print("{} — design study, {} points\n\n", ship.info.name, n);
    print_table(st, points, base, times);
  }
  return kExitOk;
}

int run_optimise(const StudyOptions& o) {
  check_threads(o.threads);
  MpiSession mpi;
  if (mpi.rank() != 0) return kExitOk;  // the search is sequential: rank 0 runs it (docs/studies.md)
  const engine::Ship ship = load_ship(o.ship);
  const engine::Study st = io::read_study(o.study, ship, o.ship);
  if (!st.optimise)
    throw InputError(o.study, "the study has no `optimise:` section",
                     "add optimise: {maximise: attained_index} or {minimise: NAME, subject_to: [passes]}");
  regulations::FloodingCache cache;
  engine::CarvingCache carvings;  // the best variant is written from the optimiser's own carving
  regulations::IndexOptions options;
  options.threads = o.threads;
  ProgressBar bar(o.out.json, o.progress);
  const ProgressCallback tell = bar.callback();
  std::size_t count = 0;
  const engine::StudyPoint base = engine::evaluate_variant(
      ship, st.parameters, engine::base_values(st.parameters), st.keep, &cache, options, &carvings);
  const engine::OptimiseResult r = engine::optimise_study(
      ship, st, &cache, options,
      [&](const engine::StudyPoint&) {
        ++count;
        if (tell)
          tell({"optimiser evaluations", count, static_cast<std::size_t>(st.optimise->max_evaluations)});
      },
      &carvings);
  bar.finish(fmt::format("optimise: {} evaluations", r.history.size()));
  const bool times = !o.no_times;
  if (!o.write.empty()) {
    if (!r.found)
      throw InputError("--write " + o.write, "there is no best variant to write (" + r.message + ")",
                       "widen the ranges or allow more evaluations");
    const engine::Ship best =
        engine::apply_study(ship, st.parameters, r.best.values, st.keep, &carvings, o.threads);
    io::write_ship_variant(o.ship, ship, best, o.write);
    std::cerr << "floodline: best variant written to " << o.write << "\n";
  }
  if (!o.out_dir.empty()) {
    prepare_out_dir(o.out_dir);
    report::write_study_page(o.out_dir, ship, st, base, r.history, r.found ? &r.best : nullptr);
  }
  if (o.out.json) {
    json doc;
    doc["ship"] = ship.info.name;
    doc["algorithm"] = r.algorithm;
    doc["message"] = r.message;
    doc["found"] = r.found;
    doc["base"] = point_json(st, base, nullptr, times);
    if (r.found) doc["best"] = point_json(st, r.best, &base, times);
    doc["evaluations"] = json::array();
    for (const auto& p : r.history) doc["evaluations"].push_back(point_json(st, p, &base, times));
    std::cout << doc.dump(2) << "\n";
  } else {
    fmt::print("{} — optimisation by {}: {}\n\n", ship.info.name, r.algorithm, r.message);
    print_table(st, r.history, base, times);
    if (r.found) {
      fmt::print("\nbest:\n");
      print_table(st, {r.best}, base, times);
    } else {
      fmt::print("\nno best variant: {}\n",
                 st.optimise->subject_to_passes ? "none evaluated passes" : "none computed");
    }
  }
  return r.found ? kExitOk : kExitNoAnswer;
}

void common_options(CLI::App* cmd, StudyOptions& o) {
  cmd->add_option("ship", o.ship, "ship file (YAML)")->required();
  cmd->add_option("study", o.study, "study file (YAML, docs/studies.md)")->required();
  cmd->add_option("--threads", o.threads,
                  "worker threads per process (0 = every core); results do not depend on it");
  cmd->add_option("-o,--output", o.out_dir, "folder for study.json, study.csv and the study page study.html");
  cmd->add_flag(
      "--no-times", o.no_times,
      "leave out the seconds and reuse counts (the output is then the same for any threads and ranks)");
  add_json_flag(cmd, o.out);
  add_progress_flags(cmd, o.progress);
}

}  // namespace

void add_study(CLI::App& app, Commands& commands) {
  auto o = std::make_shared<StudyOptions>();
  auto* cmd =
      app.add_subcommand("study", "attained index of every variant of a design sweep (bulkheads, decks)");
  common_options(cmd, *o);
  add_csv_flag(cmd, o->out, "one row per point on stdout");
  commands.push_back({cmd, &o->out, [o] { return run_study(*o); }});

  auto p = std::make_shared<StudyOptions>();
  auto* opt = app.add_subcommand("optimise", "the best variant of a design study (NLopt COBYLA / BOBYQA)");
  common_options(opt, *p);
  opt->add_option("--write", p->write,
                  "write the best variant as a ship file (floodline index reproduces it)");
  commands.push_back({opt, &p->out, [p] { return run_optimise(*p); }});
}

}  // namespace floodline::cli
