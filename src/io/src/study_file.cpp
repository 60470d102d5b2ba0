// The design-study file (docs/studies.md) and the writer of a study's variant as a ship file.
#include "floodline/io/study_file.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "floodline/base/error.hpp"
#include "yaml_reader.hpp"

namespace floodline::io {

namespace fs = std::filesystem;
using namespace engine;

namespace {

StudyParameter read_parameter(const YAML::Node& node, const std::string& path, std::size_t i,
                              const Ship& ship) {
  MapReader r(node, path, "parameters[" + std::to_string(i) + "]");
  StudyParameter p;
  p.name = r.name("name");
  p.where = r.where_key("name");
  const char* kinds[] = {"transverse_bulkhead", "longitudinal_bulkhead", "deck"};
  int given = 0;
  for (const char* k : kinds) given += r.has(k) ? 1 : 0;
  if (given != 1)
    throw InputError(p.where,
                     "parameter '" + p.name +
                         "' needs exactly one of transverse_bulkhead, "
                         "longitudinal_bulkhead and deck",
                     "e.g. transverse_bulkhead: {x_m: 78}");
  if (r.has("transverse_bulkhead")) {
    p.kind = PlaneKind::transverse_bulkhead;
    MapReader t(r.child("transverse_bulkhead"), path, r.key_path("transverse_bulkhead"));
    p.base_m = t.number("x_m");
    t.finish();
  } else if (r.has("longitudinal_bulkhead")) {
    p.kind = PlaneKind::longitudinal_bulkhead;
    MapReader t(r.child("longitudinal_bulkhead"), path, r.key_path("longitudinal_bulkhead"));
    p.base_m = t.number("y_m");
    if (t.has("zones")) {
      const std::vector<double> z = t.numbers("zones", 2);
      for (double v : z)
        if (v != std::floor(v) || v < 1 || v > 1000)
          throw InputError(t.where_key("zones"), "zones are whole numbers from 1 (the aft zone)",
                           "write zones: [first, last]");
      p.first_zone = static_cast<int>(z[0]);
      p.last_zone = static_cast<int>(z[1]);
    }
    t.finish();
  } else {
    p.kind = PlaneKind::deck;
    MapReader t(r.child("deck"), path, r.key_path("deck"));
    p.base_m = t.number("z_m");
    t.finish();
  }
  const std::vector<double> range = r.numbers("range_m", 2);
  p.lower_m = range[0];
  p.upper_m = range[1];
  if (!(p.upper_m >= p.lower_m))
    throw InputError(r.where_key("range_m"), "the range must be [lower, upper] with lower <= upper",
                     "write range_m: [70, 86]");
  if (p.base_m < p.lower_m - 1e-12 || p.base_m > p.upper_m + 1e-12)
    throw InputError(r.where_key("range_m"),
                     "the base design's plane (" + short_number(p.base_m) + " m) lies outside range_m",
                     "widen the range to hold the base design (it is the study's reference)");
  r.finish();
  plane_members(ship, p);  // nothing on the plane: an error now, with its line
  return p;
}

// The keys of a map of parameter: value, each a plain non-empty name, read before any value is looked up (a
// lookup of a key that is not there adds it to the map, which must not happen while the map is iterated: the
// study fuzzer found the heap overflow that made).
std::vector<std::string> parameter_names(const YAML::Node& map, const std::string& path,
                                         const std::string& key) {
  std::vector<std::string> names;
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (!it->first.IsScalar() || it->first.Scalar().empty())
      throw InputError(io::where(path, it->first, key), "each entry needs a parameter's name as its key",
                       "write {NAME: VALUE}");
    names.push_back(it->first.Scalar());
  }
  return names;
}

SweepSpec read_sweep(MapReader& top, const std::string& path) {
  SweepSpec s;
  MapReader r(top.child("sweep"), path, "sweep");
  s.where = top.where_key("sweep");
  int given = int(r.has("grid")) + int(r.has("list")) + int(r.has("lhs"));
  if (given != 1)
    throw InputError(s.where, "the sweep needs exactly one of grid, list and lhs",
                     "e.g. sweep: {grid: {bhd78: 9}}");
  if (r.has("grid")) {
    s.kind = SweepSpec::Kind::grid;
    YAML::Node g = r.child("grid");
    if (!g.IsMap())
      throw InputError(r.where_key("grid"), "expected a map of parameter: count", "grid: {bhd78: 9}");
    MapReader gr(g, path, "sweep.grid");
    for (const std::string& name : parameter_names(g, path, "sweep.grid"))
      s.grid.push_back({name, gr.integer(name, 0)});
  } else if (r.has("list")) {
    s.kind = SweepSpec::Kind::list;
    YAML::Node l = r.child("list");
    if (!l.IsSequence())
      throw InputError(r.where_key("list"), "expected a list of points", "list: [{bhd78: 72}, {bhd78: 80}]");
    for (std::size_t i = 0; i < l.size(); ++i) {
      if (!l[i].IsMap())
        throw InputError(io::where(path, l[i], "sweep.list"), "each point is a map of parameter: value",
                         "write {bhd78: 72}");
      MapReader pr(l[i], path, "sweep.list[" + std::to_string(i) + "]");
      std::vector<std::pair<std::string, double>> point;
      for (const std::string& name : parameter_names(l[i], path, "sweep.list"))
        point.push_back({name, pr.number(name)});
      s.list.push_back(std::move(point));
    }
  } else {
    s.kind = SweepSpec::Kind::lhs;
    MapReader l(r.child("lhs"), path, "sweep.lhs");
    s.lhs_samples = l.integer("samples", 0);
    const int seed = l.integer("seed", 1);
    if (seed < 0) throw InputError(l.where_key("seed"), "the seed must not be negative", "e.g. seed: 1");
    s.lhs_seed = static_cast<std::uint64_t>(seed);
    l.finish();
  }
  r.finish();
  return s;
}

OptimiseSpec read_optimise(MapReader& top, const std::string& path) {
  OptimiseSpec o;
  MapReader r(top.child("optimise"), path, "optimise");
  o.where = top.where_key("optimise");
  const int given = int(r.has("maximise")) + int(r.has("minimise"));
  if (given != 1)
    throw InputError(o.where, "optimise needs exactly one of maximise and minimise",
                     "optimise: {maximise: attained_index} or {minimise: PARAMETER, subject_to: [passes]}");
  if (r.has("maximise")) {
    const std::string what = r.text("maximise");
    if (what == "attained_index") {
      o.objective = Objective::maximise_attained_index;
    } else {
      o.objective = Objective::maximise_parameter;
      o.parameter = what;
    }
  } else {
    o.objective = Objective::minimise_parameter;
    o.parameter = r.text("minimise");
    if (o.parameter == "attained_index")
      throw InputError(r.where_key("minimise"), "minimising the attained index is not a design goal",
                       "maximise: attained_index, or minimise a parameter subject_to: [passes]");
  }
  if (r.has("subject_to")) {
    YAML::Node st = r.child("subject_to");
    if (!st.IsSequence())
      throw InputError(r.where_key("subject_to"), "expected a list of constraints", "subject_to: [passes]");
    for (std::size_t i = 0; i < st.size(); ++i) {
      const std::string c = st[i].as<std::string>();
      if (c != "passes")
        throw InputError(
            r.where_key("subject_to"), "unknown constraint '" + printable_excerpt(c) + "'",
            "the constraint is `passes` (A >= R and the partial indices >= their floors, Reg. 6)");
      o.subject_to_passes = true;
    }
  }
  if (o.objective != Objective::maximise_attained_index && !o.subject_to_passes)
    throw InputError(o.where, "moving a parameter to its bound without a constraint needs no optimiser",
                     "add subject_to: [passes]");
  o.max_evaluations = r.integer("max_evaluations", o.max_evaluations);
  if (auto t = r.optional_positive("x_tolerance_m")) o.x_tolerance_m = *t;
  r.finish();
  return o;
}

}  // namespace

namespace {
Study read_study_yaml(const std::string& path, const Ship& ship, const std::string& ship_path);
}  // namespace

Study read_study(const std::string& path, const Ship& ship, const std::string& ship_path) {
  return with_yaml_errors(path, [&] { return read_study_yaml(path, ship, ship_path); });
}

namespace {
Study read_study_yaml(const std::string& path, const Ship& ship, const std::string& ship_path) {
  const YAML::Node root = io::load_yaml_file(path, "study file");
  if (!root || !root.IsMap()) throw InputError(path, "the study file is empty", "see docs/studies.md");
  MapReader top(root, path, "");
  Study st;
  st.ship_path = ship_path;
  if (auto s = top.optional_text("ship")) {
    const fs::path named = fs::path(path).parent_path() / *s;
    std::error_code ec;
    if (!fs::equivalent(named, ship_path, ec))
      throw InputError(
          top.where_key("ship"),
          "the study is for '" + printable_excerpt(named.string(), 200) + "' but the command line gives '" +
              printable_excerpt(ship_path, 200) + "'",
          "give the study's ship on the command line, or correct `ship:` (relative to the study file)");
  }
  YAML::Node ps = top.child("parameters");
  if (!ps.IsSequence() || ps.size() == 0)
    throw InputError(top.where_key("parameters"), "expected a list of parameters",
                     "- {name: bhd78, transverse_bulkhead: {x_m: 78}, range_m: [70, 86]}");
  if (ps.size() > 100)
    throw InputError(top.where_key("parameters"), "more than 100 parameters", "a study varies a few planes");
  std::set<std::string> names;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    StudyParameter p = read_parameter(ps[i], path, i, ship);
    if (!names.insert(p.name).second)
      throw InputError(p.where, "parameter '" + p.name + "' is given twice", "rename one");
    st.parameters.push_back(std::move(p));
  }
  if (auto k = top.optional_text("keep")) {
    if (*k == "fraction")
      st.keep = KeepTanks::fraction;
    else if (*k == "volume")
      st.keep = KeepTanks::volume;
    else
      throw InputError(top.where_key("keep"), "unknown keep '" + printable_excerpt(*k) + "'",
                       "keep: fraction (tank fills as fractions of capacity) or keep: volume");
  }
  if (top.has("sweep")) st.sweep = read_sweep(top, path);
  if (top.has("optimise")) st.optimise = read_optimise(top, path);
  top.finish();
  if (!st.sweep && !st.optimise)
    throw InputError(path, "the study has neither a sweep nor an optimise section",
                     "add sweep: {grid: {NAME: 9}} or optimise: {maximise: attained_index}");
  if (st.sweep) sweep_points(st.parameters, *st.sweep);  // names and ranges checked now, with the file's line
  return st;
}
}  // namespace

namespace {

std::string exact(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

YAML::Node pair_node(double a, double b) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.push_back(exact(a));
  n.push_back(exact(b));
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// A path of the base file, relative to its folder, as the new file's folder sees it.
std::string rebase(const std::string& rel, const fs::path& from_dir, const fs::path& to_dir) {
  const fs::path p = fs::path(rel).is_absolute() ? fs::path(rel) : fs::absolute(from_dir / rel);
  std::error_code ec;
  const fs::path r = fs::proximate(p, fs::absolute(to_dir), ec);
  return ec ? p.string() : r.generic_string();
}

// A variant's moved mesh compartment, written beside the ship file at `out_path` as OFF (17 significant
// digits: it reads back to the same bits) in ship axes: "best.yaml" and compartment 13 "T60" give
// "best.13.T60.off". Returns the file's name.
std::string write_compartment_mesh(const fs::path& out_path, std::size_t index, const std::string& name,
                                   const hull::TriangleMesh& mesh) {
  std::string safe;
  for (char ch : name) safe += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' ? ch : '_';
  const std::string file = out_path.stem().string() + "." + std::to_string(index + 1) + "." + safe + ".off";
  hull::write_mesh_file(mesh, (out_path.parent_path() / file).string());
  return file;
}

}  // namespace

void write_ship_variant(const std::string& base_path, const Ship& base, const Ship& variant,
                        const std::string& out_path) {
  YAML::Node root = io::load_yaml_file(base_path, "ship file");
  const fs::path from_dir = fs::path(base_path).parent_path();
  const fs::path to_dir = fs::path(out_path).parent_path();
  if (YAML::Node hull = root["hull"]) {
    for (const char* key : {"offsets", "mesh"})
      if (hull[key]) hull[key] = rebase(hull[key].as<std::string>(), from_dir, to_dir);
  }
  YAML::Node cs = root["compartments"];
  for (std::size_t i = 0; cs && i < cs.size() && i < variant.compartments.size(); ++i) {
    const compartments::Compartment& c = variant.compartments[i];
    if (c.from_mesh() && c.own_mesh != base.compartments[i].own_mesh) {
      // Moved by the study: its mesh as the variant has it (validated, repaired if it was), in ship axes.
      cs[i]["mesh"] = write_compartment_mesh(out_path, i, c.name, *c.own_mesh);
      cs[i].remove("repair");
      cs[i]["units"] = "m";
      YAML::Node axes(YAML::NodeType::Map);
      axes["x"] = "forward";
      axes["y"] = "port";
      axes["z"] = "up";
      axes.SetStyle(YAML::EmitterStyle::Flow);
      cs[i]["axes"] = axes;
      cs[i]["origin_m"] = YAML::Load("[0, 0, 0]");
      continue;
    }
    if (cs[i]["mesh"]) {
      cs[i]["mesh"] = rebase(cs[i]["mesh"].as<std::string>(), from_dir, to_dir);
      continue;
    }
    const compartments::Box& a = base.compartments[i].region;
    const compartments::Box& b = variant.compartments[i].region;
    if (a.x_m == b.x_m && a.y_m == b.y_m && a.z_m == b.z_m) continue;
    YAML::Node box = cs[i]["box"];
    box["x_m"] = pair_node(b.x_m[0], b.x_m[1]);
    box["y_m"] = pair_node(b.y_m[0], b.y_m[1]);
    box["z_m"] = pair_node(b.z_m[0], b.z_m[1]);
  }
  if (variant.subdivision && base.subdivision &&
      variant.subdivision->data.zones_x_m != base.subdivision->data.zones_x_m) {
    YAML::Node z(YAML::NodeType::Sequence);
    for (double v : variant.subdivision->data.zones_x_m) z.push_back(exact(v));
    z.SetStyle(YAML::EmitterStyle::Flow);
    root["subdivision"]["zones_x_m"] = z;
  }
  YAML::Node lcs = root["loadcases"];
  for (std::size_t l = 0; lcs && l < lcs.size() && l < variant.loadcases.size(); ++l) {
    YAML::Node tanks = lcs[l]["tanks"];
    const LoadCase& lc = variant.loadcases[l];
    for (std::size_t t = 0; tanks && t < tanks.size() && t < lc.fills.size(); ++t) {
      const TankFillSpec& now = lc.fills[t];
      const TankFillSpec& was = base.loadcases[l].fills[t];
      if (now.kind == was.kind && now.value == was.value) continue;
      for (const char* key : {"fill", "volume_m3", "sounding_m"}) tanks[t].remove(key);
      tanks[t][now.kind == compartments::FillKind::fraction ? "fill" : "volume_m3"] = exact(now.value);
    }
  }
  YAML::Emitter out;
  out << YAML::Comment("Written by floodline from " + fs::path(base_path).filename().string() +
                       " (a design-study variant); numbers to 17 digits")
      << root;
  std::ofstream f(out_path);
  if (!f)
    throw InputError(out_path, "cannot write the ship file", "check that the folder exists and is writable");
  f << out.c_str() << "\n";
  if (!f) throw InputError(out_path, "writing the ship file failed", "check the disk space");
}

}  // namespace floodline::io
