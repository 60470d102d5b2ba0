// Reading ship files (YAML, interfaces.md "Ship file"): the one I/O place that turns a file into structs.
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "floodline/engine/ship.hpp"
#include "floodline/hull/error.hpp"
#include "floodline/hull/mesh.hpp"
#include "yaml_reader.hpp"

namespace floodline::engine {
namespace {

namespace fs = std::filesystem;
using io::MapReader;

std::string fixed(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct HullSource {
  hull::TriangleMesh mesh;
  hull::HullParticulars particulars;
  std::string description, source;
};

HullSource read_hull(MapReader& ship_reader, const std::string& file, const fs::path& dir) {
  MapReader r(ship_reader.child("hull"), file, "hull");
  const char* kinds[] = {"box", "offsets", "mesh", "wigley"};
  int count = 0;
  for (const char* k : kinds) count += r.has(k) ? 1 : 0;
  if (count != 1)
    throw InputError(ship_reader.where_key("hull"),
                     count == 0 ? "no hull geometry given" : "more than one hull geometry given",
                     "give exactly one of hull.box, hull.offsets, hull.mesh, hull.wigley");
  HullSource h;
  const auto lpp = r.optional_positive("lpp_m");
  const auto x_ref = r.optional_number("x_reference_m");
  if (r.has("box")) {
    MapReader b(r.child("box"), file, "hull.box");
    const double l = b.positive("length_m"), br = b.positive("breadth_m"), d = b.positive("depth_m");
    b.finish();
    h.mesh = hull::make_box_mesh(l, br, d);
    h.particulars = {l, br, d, 0.5 * l};
    h.description = "box " + fixed(l) + " x " + fixed(br) + " x " + fixed(d) + " m";
    h.source = b.where_key("length_m");
  } else if (r.has("wigley")) {
    MapReader w(r.child("wigley"), file, "hull.wigley");
    hull::WigleyParameters p;
    p.length_m = w.positive("length_m");
    p.breadth_m = w.positive("breadth_m");
    p.draft_m = w.positive("draft_m");
    p.depth_m = w.positive("depth_m");
    p.stations = w.integer("stations", p.stations);
    p.waterlines = w.integer("waterlines", p.waterlines);
    if (p.depth_m < p.draft_m)
      throw InputError(w.where_key("depth_m"), "depth is below the design draft", "give depth_m >= draft_m");
    if (p.stations < 3 || p.waterlines < 2)
      throw InputError(w.where_key(p.stations < 3 ? "stations" : "waterlines"), "too few for a hull",
                       "use at least 3 stations and 2 waterlines");
    w.finish();
    h.mesh = hull::make_wigley_mesh(p);
    h.particulars = {p.length_m, p.breadth_m, p.depth_m, 0.5 * p.length_m};
    h.description = "wigley " + fixed(p.length_m) + " x " + fixed(p.breadth_m) + " x " + fixed(p.draft_m) +
                    " m (" + std::to_string(p.stations) + " stations, " + std::to_string(p.waterlines) +
                    " waterlines)";
    h.source = w.where_key("length_m");
  } else if (r.has("offsets")) {
    const std::string rel = r.text("offsets");
    const std::string path = (dir / rel).string();
    const auto stations = read_offsets_csv(path);
    h.mesh = hull::loft_stations(stations, path);
    h.particulars = hull::particulars_from_extent(h.mesh);
    h.description = "offsets " + rel + " (" + std::to_string(stations.size()) + " stations)";
    h.source = path;
  } else {
    const std::string rel = r.text("mesh");
    const std::string path = (dir / rel).string();
    h.mesh = hull::read_mesh_file(path);
    h.particulars = hull::particulars_from_extent(h.mesh);
    h.description = "mesh " + rel + " (" + std::to_string(h.mesh.triangles.size()) + " triangles)";
    h.source = path;
  }
  if (lpp) {
    h.particulars.length_m = *lpp;
    h.particulars.x_reference_m = 0.5 * *lpp;
  }
  if (x_ref) h.particulars.x_reference_m = *x_ref;
  r.finish();
  return h;
}

std::array<double, 2> range2(MapReader& r, const std::string& key) {
  const auto v = r.numbers(key, 2);
  if (!(v[1] > v[0]))
    throw InputError(r.where_key(key), "the range [" + fixed(v[0]) + ", " + fixed(v[1]) + "] is empty",
                     "write [min, max] with min < max");
  return {v[0], v[1]};
}

}  // namespace

const LoadCase& Ship::loadcase(const std::string& name) const {
  for (const auto& lc : loadcases)
    if (lc.name == name) return lc;
  std::string known;
  for (const auto& lc : loadcases) known += (known.empty() ? "" : ", ") + lc.name;
  throw InputError("--loadcase " + name, "no load case named '" + name + "' in " + source_path,
                   known.empty() ? "add a load case under `loadcases:`" : "use one of: " + known);
}

Ship load_ship(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "ship file does not exist", "check the path");
  std::ifstream in(path);
  if (!in.good()) throw InputError(path, "ship file cannot be read", "check its permissions");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1), "malformed YAML: " + e.msg,
                     "fix the YAML syntax on that line (indentation, colons, brackets)");
  }
  if (!root || root.IsNull())
    throw InputError(path, "the ship file is empty", "see examples/box-barge/ship.yaml");
  MapReader top(root, path, "");
  const fs::path dir = fs::path(path).parent_path();

  MapReader s(top.child("ship"), path, "ship");
  ShipInfo info;
  info.name = s.text("name");
  const std::string type = s.text("type");
  if (type == "cargo")
    info.type = ShipType::cargo;
  else if (type == "passenger")
    info.type = ShipType::passenger;
  else
    throw InputError(s.where_key("type"), "unknown ship type '" + type + "'", "use cargo or passenger");
  info.subdivision_length_m = s.positive("subdivision_length_m");
  info.breadth_m = s.positive("breadth_m");
  hull::Environment env;
  if (auto rho = s.optional_positive("water_density_t_per_m3")) env.water_density_t_per_m3 = *rho;
  s.finish();

  HullSource hs = read_hull(top, path, dir);
  std::vector<std::string> warnings;
  hull::Hull hull = hull::make_hull(std::move(hs.mesh), hs.particulars, hs.source, &warnings);

  Ship ship{path, info, env, std::move(hull), hs.description, {}, {}, {}, std::nullopt, std::move(warnings)};

  std::set<std::string> names;
  if (YAML::Node lcs = top.child("loadcases", false)) {
    if (!lcs.IsSequence())
      throw InputError(io::where(path, lcs, "loadcases"), "expected a list of load cases",
                       "write `- name: ...`");
    for (std::size_t i = 0; i < lcs.size(); ++i) {
      MapReader l(lcs[i], path, "loadcases[" + std::to_string(i) + "]");
      LoadCase lc;
      lc.name = l.text("name");
      if (!names.insert(lc.name).second)
        throw InputError(l.where_key("name"), "load case '" + lc.name + "' is defined twice", "rename one");
      lc.displacement_t = l.positive("displacement_t");
      lc.lcg_m = l.number("lcg_m");
      lc.tcg_m = l.number("tcg_m");
      lc.vcg_m = l.number("vcg_m");
      l.finish();
      ship.loadcases.push_back(lc);
    }
  }

  std::set<std::string> compartment_names;
  if (YAML::Node cs = top.child("compartments", false)) {
    if (!cs.IsSequence())
      throw InputError(io::where(path, cs, "compartments"), "expected a list of compartments",
                       "write `- name: ...`");
    static const std::set<std::string> kTypes = {"void",      "stores",    "accommodation",
                                                 "machinery", "dry_cargo", "container",
                                                 "ro_ro",     "liquid",    "cargo_liquid"};
    for (std::size_t i = 0; i < cs.size(); ++i) {
      MapReader c(cs[i], path, "compartments[" + std::to_string(i) + "]");
      CompartmentSpec spec;
      spec.name = c.text("name");
      if (!compartment_names.insert(spec.name).second)
        throw InputError(c.where_key("name"), "compartment '" + spec.name + "' is defined twice",
                         "rename one");
      MapReader b(c.child("box"), path, c.key_path("box"));
      spec.x_m = range2(b, "x_m");
      spec.y_m = range2(b, "y_m");
      spec.z_m = range2(b, "z_m");
      b.finish();
      spec.permeability = c.optional_number("permeability");
      if (spec.permeability && (*spec.permeability < 0.0 || *spec.permeability > 1.0))
        throw InputError(c.where_key("permeability"), "permeability must lie in [0, 1]",
                         "give the fraction of the volume that water can fill");
      spec.space_type = c.optional_text("type");
      if (spec.space_type && !kTypes.count(*spec.space_type))
        throw InputError(c.where_key("type"), "unknown space type '" + *spec.space_type + "'",
                         "use void, stores, accommodation, machinery, dry_cargo, container, ro_ro, liquid or "
                         "cargo_liquid");
      c.finish();
      ship.compartments.push_back(spec);
    }
  }

  if (YAML::Node ds = top.child("damage_cases", false)) {
    if (!ds.IsSequence())
      throw InputError(io::where(path, ds, "damage_cases"), "expected a list of damage cases",
                       "write `- name: ...`");
    for (std::size_t i = 0; i < ds.size(); ++i) {
      MapReader d(ds[i], path, "damage_cases[" + std::to_string(i) + "]");
      DamageCaseSpec spec;
      spec.name = d.text("name");
      YAML::Node list = d.child("compartments");
      if (!list.IsSequence() || list.size() == 0)
        throw InputError(d.where_key("compartments"), "expected a non-empty list of compartment names",
                         "write [C1, C2]");
      for (std::size_t k = 0; k < list.size(); ++k) {
        const std::string n = d.to_text(list[k], d.key_path("compartments"));
        if (!compartment_names.count(n))
          throw InputError(io::where(path, list[k], d.key_path("compartments")),
                           "unknown compartment '" + n + "'",
                           "name a compartment defined under `compartments:`");
        spec.compartments.push_back(n);
      }
      d.finish();
      ship.damage_cases.push_back(spec);
    }
  }

  if (YAML::Node sub = top.child("subdivision", false)) {
    MapReader r(sub, path, "subdivision");
    SubdivisionSpec spec;
    spec.zones_x_m = r.numbers("zones_x_m");
    if (spec.zones_x_m.size() < 2)
      throw InputError(r.where_key("zones_x_m"), "needs at least two zone limits",
                       "list the aft and forward limits");
    for (std::size_t k = 1; k < spec.zones_x_m.size(); ++k)
      if (!(spec.zones_x_m[k] > spec.zones_x_m[k - 1]))
        throw InputError(r.where_key("zones_x_m"),
                         "zone limits must increase; limit " + std::to_string(k + 1) + " (" +
                             fixed(spec.zones_x_m[k]) + " m) is not above the one before",
                         "list the limits from aft to forward");
    MapReader ic(r.child("initial_conditions"), path, "subdivision.initial_conditions");
    for (auto [key, target] :
         {std::pair<const char*, std::string*>{"ds", &spec.ds}, {"dp", &spec.dp}, {"dl", &spec.dl}}) {
      *target = ic.text(key);
      if (!names.count(*target))
        throw InputError(ic.where_key(key), "initial condition names unknown load case '" + *target + "'",
                         "name a load case defined under `loadcases:`");
    }
    ic.finish();
    r.finish();
    ship.subdivision = spec;
  }
  top.finish();
  return ship;
}

}  // namespace floodline::engine
