// Reading ship files (YAML, interfaces.md "Ship file"): the one I/O place that turns a file into structs.
// (~610 lines: one reader per section of the file, in the order of the file; the next section that grows
// gets a file of its own, as offsets_csv.cpp did.)
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "floodline/base/error.hpp"
#include "floodline/engine/plausibility.hpp"
#include "floodline/hull/mesh.hpp"
#include "floodline/hull/parametric.hpp"
#include "floodline/io/ship_file.hpp"
#include "floodline/regulations/intermediate.hpp"
#include "yaml_reader.hpp"

namespace floodline::io {
using namespace engine;  // the ship is made of engine types
namespace {

namespace fs = std::filesystem;

std::string fixed(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Generated hulls: at most 10 001 stations and 2 001 waterlines (40 million triangles, a few GB) — a typo
// of 10⁹ stations is bad input, not an allocation that exhausts the machine.
void check_lofting_counts(MapReader& w, int stations, int waterlines) {
  if (stations > 10001)
    throw InputError(w.where_key("stations"), "more than 10 001 stations",
                     "a hull needs far fewer (81 is plenty)");
  if (waterlines > 2001)
    throw InputError(w.where_key("waterlines"), "more than 2 001 waterlines",
                     "a hull needs far fewer (41 is plenty)");
}

struct HullSource {
  hull::TriangleMesh mesh;
  hull::HullParticulars particulars;
  std::string description, source;
  hull::MeshFrame frame;                   // of the mesh file (compartment meshes share it)
  std::optional<MeshRepairRecord> repair;  // when `repair: true`
};

// `units`, `axes` and `origin_m` beside a `mesh:` (docs/ship-file.md).
hull::MeshFrame read_mesh_frame(MapReader& r) {
  hull::MeshFrame f;
  if (auto u = r.optional_text("units")) {
    if (*u == "m")
      f.metres_per_unit = 1.0;
    else if (*u == "mm")
      f.metres_per_unit = 0.001;
    else if (*u == "ft")
      f.metres_per_unit = 0.3048;
    else
      throw InputError(r.where_key("units"), "unknown unit '" + *u + "'", "use m, mm or ft");
  }
  if (r.has("axes")) {
    MapReader a(r.child("axes"), r.file(), r.key_path("axes"));
    auto axis = [&](const char* key, const char* plus, const char* minus, bool& positive) {
      if (auto t = a.optional_text(key)) {
        if (*t == plus)
          positive = true;
        else if (*t == minus)
          positive = false;
        else
          throw InputError(a.where_key(key), "unknown direction '" + *t + "'",
                           std::string("use ") + plus + " or " + minus + " (the way the file's " + key +
                               " axis points on the ship)");
      }
    };
    axis("x", "forward", "aft", f.x_forward);
    axis("y", "port", "starboard", f.y_port);
    axis("z", "up", "down", f.z_up);
    a.finish();
  }
  if (r.has("origin_m")) {
    const auto o = r.numbers("origin_m", 3);
    f.origin_m = {o[0], o[1], o[2]};
  }
  return f;
}

// One warning line per repaired mesh: what changed, where, and the volume before and after.
std::string repair_summary(const MeshRepairRecord& rec) {
  std::ostringstream s;
  s << rec.file << ": repair: true: ";
  if (!rec.repair.changed()) {
    s << "nothing to repair";
    return s.str();
  }
  for (std::size_t i = 0; i < rec.repair.changes.size(); ++i) s << (i ? "; " : "") << rec.repair.changes[i];
  s.precision(10);
  s << "; " << rec.triangles_before << " → " << rec.triangles_after << " triangles, enclosed volume "
    << rec.repair.volume_before_m3 << " → " << rec.repair.volume_after_m3 << " m³";
  return s.str();
}

// Repairs a mesh read from `path` and records what changed for warnings and JSON.
MeshRepairRecord repair_mesh(hull::TriangleMesh& mesh, const std::string& path) {
  // Gaps narrower than a millionth of the mesh's size are export round-off, not geometry.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double tol = mesh.vertices.empty() ? 0.0 : 1e-6 * (hi - lo).norm();
  MeshRepairRecord rec;
  rec.file = path;
  rec.triangles_before = mesh.triangles.size();
  rec.repair = hull::repair_mesh(mesh, tol);
  rec.triangles_after = mesh.triangles.size();
  return rec;
}

// The path of the file `rel` that the ship file names under `key`, relative to the ship file's folder `dir`
// (or absolute), checked to exist here so that the error names the line and key that gave it and the path
// looked for (the reader that opens it would name only the path, which a ship file given as `ship.yaml`
// leaves bare).
std::string referenced_file(const MapReader& r, const std::string& key, const std::string& rel,
                            const fs::path& dir, const std::string& what) {
  const fs::path p = dir / rel;
  std::error_code ec;
  if (!fs::exists(p, ec)) {
    const fs::path shown = fs::absolute(p, ec);
    throw InputError(r.where_key(key),
                     what + " '" + rel + "' does not exist (looked for " +
                         (ec ? p : shown.lexically_normal()).string() + ")",
                     "give its path relative to the folder of the ship file, or an absolute path");
  }
  return p.string();
}

HullSource read_hull(MapReader& ship_reader, const std::string& file, const fs::path& dir) {
  MapReader r(ship_reader.child("hull"), file, "hull");
  const char* kinds[] = {"box", "offsets", "mesh", "wigley", "parametric"};
  int count = 0;
  for (const char* k : kinds) count += r.has(k) ? 1 : 0;
  if (count != 1)
    throw InputError(ship_reader.where_key("hull"),
                     count == 0 ? "no hull geometry given" : "more than one hull geometry given",
                     "give exactly one of hull.box, hull.offsets, hull.mesh, hull.wigley, hull.parametric");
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
    check_lofting_counts(w, p.stations, p.waterlines);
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
  } else if (r.has("parametric")) {
    MapReader w(r.child("parametric"), file, "hull.parametric");
    hull::ParametricHullSpec p;
    p.lpp_m = w.positive("lpp_m");
    p.breadth_m = w.positive("breadth_m");
    p.depth_m = w.positive("depth_m");
    p.draft_m = w.positive("draft_m");
    p.cb = w.positive("cb");
    p.cp = w.positive("cp");
    p.cm = w.positive("cm");
    p.cwp = w.positive("cwp");
    p.lcb_m = w.positive("lcb_m");
    if (auto km = w.optional_positive("km_m")) p.km_m = *km;
    if (auto t = w.optional_number("transom_area_ratio")) p.transom_area_ratio = *t;
    if (auto t = w.optional_number("transom_breadth_ratio")) p.transom_breadth_ratio = *t;
    if (auto t = w.optional_number("parallel_fraction")) p.parallel_fraction = *t;
    p.stations = w.integer("stations", p.stations);
    p.waterlines = w.integer("waterlines", p.waterlines);
    check_lofting_counts(w, p.stations, p.waterlines);
    w.finish();
    hull::ParametricHull g;
    try {
      g = hull::generate_parametric_hull(p);
    } catch (const InputError& e) {  // where() is the field at fault (ParametricHullSpec::validate)
      const bool field = w.has(e.where());
      throw InputError(w.where_key(field ? e.where() : "lpp_m"), e.problem(), e.fix());
    }
    if (!g.converged)
      throw InputError(w.where_key("lpp_m"),
                       "the generator could not meet the form coefficients (got Cb " + fixed(g.cb) + ", Cp " +
                           fixed(g.cp) + ", Cwp " + fixed(g.cwp) + ", LCB " + fixed(g.lcb_m) + " m, KM " +
                           fixed(g.km_m) + " m)",
                       "relax km_m or the coefficients, or change transom_* / parallel_fraction");
    h.mesh = hull::loft_stations(g.stations, "hull.parametric");
    h.particulars = {p.lpp_m, p.breadth_m, p.depth_m, 0.5 * p.lpp_m};
    h.description = "parametric " + fixed(p.lpp_m) + " x " + fixed(p.breadth_m) + " x " + fixed(p.depth_m) +
                    " m (Cb " + fixed(g.cb) + ", Cp " + fixed(g.cp) + ", Cm " + fixed(g.cm) + ", Cwp " +
                    fixed(g.cwp) + " at T " + fixed(p.draft_m) + " m)";
    h.source = w.where_key("lpp_m");
  } else if (r.has("offsets")) {
    const std::string rel = r.text("offsets");
    const std::string path = referenced_file(r, "offsets", rel, dir, "offsets file");
    const auto stations = read_offsets_csv(path);
    h.mesh = hull::loft_stations(stations, path);
    h.particulars = hull::particulars_from_extent(h.mesh);
    h.description = "offsets " + rel + " (" + std::to_string(stations.size()) + " stations)";
    h.source = path;
  } else {
    const std::string rel = r.text("mesh");
    const std::string path = referenced_file(r, "mesh", rel, dir, "mesh file");
    h.mesh = hull::read_mesh_file(path);
    h.frame = read_mesh_frame(r);
    hull::to_ship_axes(h.mesh, h.frame);
    if (r.optional_bool("repair").value_or(false)) h.repair = repair_mesh(h.mesh, path);
    h.particulars = hull::particulars_from_extent(h.mesh);
    h.description = "mesh " + rel + " (" + std::to_string(h.mesh.triangles.size()) + " triangles)";
    h.source = path;
  }
  for (const char* key : {"units", "axes", "origin_m", "repair"})
    if (!r.has("mesh") && r.has(key))
      throw InputError(r.where_key(key), std::string("`") + key + "` applies to a mesh file only",
                       "remove it, or give the hull as `mesh: FILE`");
  if (lpp) {
    // The forward perpendicular at x = Lpp must lie on the hull: beyond its forward end it cannot, and an
    // Lpp under half the hull's length is a typo (lpp_m: 1000 on a 100 m hull gave Cb 0.10).
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
    for (const auto& v : h.mesh.vertices) {
      x0 = std::min(x0, v.x());
      x1 = std::max(x1, v.x());
    }
    const double tol = 1e-6 * std::max(1.0, x1 - x0);
    if (!h.mesh.vertices.empty() && (*lpp > x1 + tol || *lpp < 0.5 * (x1 - x0)))
      throw InputError(r.where_key("lpp_m"),
                       "Lpp " + fixed(*lpp) + " m does not fit the hull, which runs from x = " + fixed(x0) +
                           " to " + fixed(x1) + " m: the forward perpendicular must lie on the hull",
                       "give Lpp between half the hull's length and its forward end (x from the AP)");
    h.particulars.length_m = *lpp;
    h.particulars.x_reference_m = 0.5 * *lpp;
    h.particulars.length_is_lpp = true;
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

namespace {

std::size_t compartment_index(const std::vector<compartments::Compartment>& cs, const std::string& name,
                              const std::string& where, const std::string& what) {
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (cs[i].name == name) return i;
  throw InputError(where, what + " names unknown compartment '" + name + "'",
                   "name a compartment defined under `compartments:`");
}

Eigen::Vector3d centre(MapReader& r) {
  return {r.number("lcg_m"), r.number("tcg_m"), r.number("vcg_m")};
}

void read_compartments(MapReader& top, const std::string& path, const hull::MeshFrame& frame, Ship& ship) {
  YAML::Node cs = top.child("compartments", false);
  if (!cs) return;
  if (!cs.IsSequence())
    throw InputError(io::where(path, cs, "compartments"), "expected a list of compartments",
                     "write `- name: ...`");
  std::vector<compartments::CompartmentDefinition> defs;
  for (std::size_t i = 0; i < cs.size(); ++i) {
    MapReader c(cs[i], path, "compartments[" + std::to_string(i) + "]");
    compartments::CompartmentDefinition d;
    d.name = c.name("name");
    d.where = c.where_key("name");
    for (const auto& earlier : defs)
      if (earlier.name == d.name)
        throw InputError(d.where,
                         "compartment '" + d.name + "' is defined twice (first at " + earlier.where + ")",
                         "rename one");
    if (c.has("box") == c.has("mesh"))
      throw InputError(d.where, "compartment '" + d.name + "' needs exactly one of box and mesh",
                       "give box: {x_m, y_m, z_m} or mesh: FILE (a closed mesh, clipped by the hull)");
    if (c.has("box")) {
      MapReader b(c.child("box"), path, c.key_path("box"));
      d.region.x_m = range2(b, "x_m");
      d.region.y_m = range2(b, "y_m");
      d.region.z_m = range2(b, "z_m");
      b.finish();
    } else {
      const std::string file = referenced_file(c, "mesh", c.text("mesh"), fs::path(path).parent_path(),
                                               "mesh file of compartment '" + d.name + "'");
      d.mesh = hull::read_mesh_file(file);
      d.where = file + " (compartment " + d.name + ")";
      // Drawn in the hull mesh's frame, or in its own where it gives one (docs/ship-file.md).
      const bool own_frame = c.has("units") || c.has("axes") || c.has("origin_m");
      hull::to_ship_axes(*d.mesh, own_frame ? read_mesh_frame(c) : frame);
      if (c.optional_bool("repair").value_or(false)) {
        MeshRepairRecord rec = repair_mesh(*d.mesh, d.where);
        ship.mesh_repairs.push_back(std::move(rec));
      }
    }
    for (const char* key : {"repair", "units", "axes", "origin_m"})
      if (!c.has("mesh") && c.has(key))
        throw InputError(c.where_key(key), std::string("`") + key + "` applies to a mesh compartment only",
                         "remove it, or give the compartment as `mesh: FILE`");
    d.permeability = c.optional_number("permeability");
    if (d.permeability && (*d.permeability < 0.0 || *d.permeability > 1.0))
      throw InputError(c.where_key("permeability"), "permeability must lie in [0, 1]",
                       "give the fraction of the volume that water can fill");
    if (auto t = c.optional_text("type")) d.type = compartments::parse_space_type(*t, c.where_key("type"));
    if (auto vented = c.optional_bool("air_vented"); vented && !*vented)
      ship.unvented_compartments.push_back(i);  // its air is trapped (floodline flood --air)
    c.finish();
    defs.push_back(d);
  }
  ship.compartments = compartments::build_compartments(ship.hull, defs);
}

void read_loadcases(MapReader& top, const std::string& path, Ship& ship) {
  YAML::Node lcs = top.child("loadcases", false);
  if (!lcs) return;
  if (!lcs.IsSequence())
    throw InputError(io::where(path, lcs, "loadcases"), "expected a list of load cases",
                     "write `- name: ...`");
  std::set<std::string> names;
  for (std::size_t i = 0; i < lcs.size(); ++i) {
    MapReader l(lcs[i], path, "loadcases[" + std::to_string(i) + "]");
    LoadCase lc;
    lc.name = l.name("name");
    lc.condition.name = lc.name;
    if (!names.insert(lc.name).second)
      throw InputError(l.where_key("name"), "load case '" + lc.name + "' is defined twice", "rename one");
    // Tanks first: the simple form's displacement and centre include them.
    if (YAML::Node tanks = l.child("tanks", false)) {
      if (!tanks.IsSequence())
        throw InputError(l.where_key("tanks"), "expected a list of tank fills",
                         "write `- {name: T1, fill: 0.5}`");
      for (std::size_t k = 0; k < tanks.size(); ++k) {
        MapReader t(tanks[k], path, l.key_path("tanks[" + std::to_string(k) + "]"));
        const std::string tank_name = t.name("name");
        compartments::TankFill fill;
        fill.tank = compartment_index(ship.compartments, tank_name, t.where_key("name"), "tank fill");
        for (const auto& earlier : lc.condition.tanks)
          if (earlier.tank == fill.tank)  // twice it would be loaded twice (140 % of its volume)
            throw InputError(t.where_key("name"),
                             "load case '" + lc.name + "' fills tank '" + tank_name + "' twice",
                             "give each tank once");
        const auto fraction = t.optional_number("fill");
        const auto volume = t.optional_number("volume_m3");
        const auto sounding = t.optional_number("sounding_m");
        if (int(fraction.has_value()) + int(volume.has_value()) + int(sounding.has_value()) != 1)
          throw InputError(t.where_key("name"),
                           "tank '" + tank_name + "' needs exactly one of fill, volume_m3, sounding_m",
                           "give the content as a fraction, a volume or a sounding");
        const compartments::Compartment& tank = ship.compartments[fill.tank];
        const std::string key = fraction ? "fill" : volume ? "volume_m3" : "sounding_m";
        fill.volume_m3 = compartments::tank_fill_volume_m3(tank,
                                                           fraction ? compartments::FillKind::fraction
                                                           : volume ? compartments::FillKind::volume_m3
                                                                    : compartments::FillKind::sounding_m,
                                                           fraction ? *fraction
                                                           : volume ? *volume
                                                                    : *sounding,
                                                           t.where_key(key));
        if (auto rho = t.optional_number("density_t_per_m3")) {
          if (!(*rho > 0))
            throw InputError(t.where_key("density_t_per_m3"), "density must be positive, got " + fixed(*rho),
                             "sea water is 1.025 t/m³, fresh water 1.0, fuel oil about 0.9");
          fill.density_t_per_m3 = *rho;
        }
        t.finish();
        lc.condition.tanks.push_back(fill);
        lc.fills.push_back({fraction ? compartments::FillKind::fraction
                            : volume ? compartments::FillKind::volume_m3
                                     : compartments::FillKind::sounding_m,
                            fraction ? *fraction
                            : volume ? *volume
                                     : *sounding});
      }
    }
    const bool simple = l.has("displacement_t");
    if (simple && (l.has("lightship") || l.has("items")))
      throw InputError(l.where_key("displacement_t"),
                       "give either displacement_t with the centre, or lightship/items",
                       "use one form per load case");
    if (simple) {
      // Displacement and centre of the whole condition, the listed tanks' contents included; KG may be given
      // as the GM it must produce and LCG as the aft draft.
      LoadCaseTotals t;
      t.where = l.where_key("displacement_t");
      t.displacement_t = l.positive("displacement_t");
      t.tcg_m = l.number("tcg_m");
      if (l.has("gm_m") == l.has("vcg_m"))
        throw InputError(l.where_key("displacement_t"),
                         "load case '" + lc.name + "' needs exactly one of vcg_m and gm_m",
                         "give the KG, or the intact GM it must produce");
      if (l.has("draft_aft_m") == l.has("lcg_m"))
        throw InputError(l.where_key("displacement_t"),
                         "load case '" + lc.name + "' needs exactly one of lcg_m and draft_aft_m",
                         "give the LCG, or the intact draft at the aft perpendicular it must produce");
      t.vcg_m = std::numeric_limits<double>::quiet_NaN();
      t.lcg_m = std::numeric_limits<double>::quiet_NaN();
      if (l.has("gm_m")) {
        t.gm_m = l.positive("gm_m");
      } else {
        t.vcg_m = l.number("vcg_m");
      }
      if (l.has("draft_aft_m")) {
        t.draft_aft_m = l.positive("draft_aft_m");
      } else {
        t.lcg_m = l.number("lcg_m");
      }
      check_displacement(ship.hull, ship.environment, t.displacement_t, l.where_key("displacement_t"),
                         lc.name);
      lc.totals = t;
      resolve_totals(ship, lc);
      check_centre_of_gravity(ship.hull, {lc.totals->lcg_m, lc.totals->tcg_m, lc.totals->vcg_m},
                              l.where_key(l.has("lcg_m") ? "lcg_m" : "displacement_t"), lc.name);
    } else {
      if (YAML::Node ls = l.child("lightship", false)) {
        MapReader r(ls, path, l.key_path("lightship"));
        lc.condition.items.push_back({"lightship", r.positive("mass_t"), centre(r)});
        r.finish();
      }
      if (YAML::Node items = l.child("items", false)) {
        if (!items.IsSequence())
          throw InputError(l.where_key("items"), "expected a list of masses",
                           "write `- {name, mass_t, lcg_m, ...}`");
        for (std::size_t k = 0; k < items.size(); ++k) {
          MapReader r(items[k], path, l.key_path("items[" + std::to_string(k) + "]"));
          const std::string n = r.text("name");
          const double m = r.number("mass_t");
          if (m < 0) throw InputError(r.where_key("mass_t"), "mass must not be negative", "give tonnes >= 0");
          lc.condition.items.push_back({n, m, centre(r)});
          r.finish();
        }
      }
      if (lc.condition.items.empty())
        throw InputError(l.where_key("name"), "load case '" + lc.name + "' has no mass",
                         "give displacement_t with lcg_m, tcg_m, vcg_m, or a lightship and items");
      double mass = 0.0;
      Eigen::Vector3d moment = Eigen::Vector3d::Zero();
      for (const auto& it : lc.condition.items) {
        mass += it.mass_t;
        moment += it.mass_t * it.centre_m;
      }
      if (mass > 0) {  // tank contents alone may make the displacement
        check_displacement(ship.hull, ship.environment, mass, l.where_key("name"), lc.name);
        check_centre_of_gravity(ship.hull, moment / mass, l.where_key("name"), lc.name);
      }
    }
    l.finish();
    ship.loadcases.push_back(lc);
  }
}

void read_damage_cases(MapReader& top, const std::string& path, Ship& ship) {
  YAML::Node ds = top.child("damage_cases", false);
  if (!ds) return;
  if (!ds.IsSequence())
    throw InputError(io::where(path, ds, "damage_cases"), "expected a list of damage cases",
                     "write `- name: ...`");
  for (std::size_t i = 0; i < ds.size(); ++i) {
    MapReader d(ds[i], path, "damage_cases[" + std::to_string(i) + "]");
    compartments::DamageCase dc;
    dc.name = d.name("name");
    for (const auto& earlier : ship.damage_cases)
      if (earlier.name == dc.name)
        throw InputError(d.where_key("name"), "damage case '" + dc.name + "' is defined twice", "rename one");
    YAML::Node list = d.child("compartments");
    if (!list.IsSequence() || list.size() == 0)
      throw InputError(d.where_key("compartments"), "expected a non-empty list of compartment names",
                       "write [C1, C2]");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string n = d.to_text(list[k], d.key_path("compartments"));
      const std::string at = io::where(path, list[k], d.key_path("compartments"));
      const std::size_t c = compartment_index(ship.compartments, n, at, "damage case '" + dc.name + "'");
      // Listed twice it would be flooded twice (C1 twice gave a draft of 8.06 m instead of 6.17 m).
      if (std::find(dc.compartments.begin(), dc.compartments.end(), c) != dc.compartments.end())
        throw InputError(at, "damage case '" + dc.name + "' lists compartment '" + n + "' twice",
                         "list it once");
      dc.compartments.push_back(c);
    }
    d.finish();
    ship.damage_cases.push_back(dc);
  }
}

void read_openings(MapReader& top, const std::string& path, Ship& ship) {
  YAML::Node os = top.child("openings", false);
  if (!os) return;
  if (!os.IsSequence())
    throw InputError(io::where(path, os, "openings"), "expected a list of openings", "write `- name: ...`");
  for (std::size_t i = 0; i < os.size(); ++i) {
    MapReader o(os[i], path, "openings[" + std::to_string(i) + "]");
    compartments::Opening op;
    op.name = o.name("name");
    for (const auto& earlier : ship.openings)
      if (earlier.name == op.name)
        throw InputError(o.where_key("name"), "opening '" + op.name + "' is defined twice", "rename one");
    const auto p = o.numbers("position_m", 3);
    op.position_m = {p[0], p[1], p[2]};
    const std::string kind = o.text("kind");
    if (kind == "unprotected")
      op.kind = compartments::OpeningKind::unprotected;
    else if (kind == "weathertight")
      op.kind = compartments::OpeningKind::weathertight;
    else if (kind == "watertight")
      op.kind = compartments::OpeningKind::watertight;
    else
      throw InputError(o.where_key("kind"), "unknown opening kind '" + kind + "'",
                       "use unprotected, weathertight or watertight");
    if (auto to = o.optional_text("leads_to"))
      op.leads_to =
          static_cast<int>(compartment_index(ship.compartments, *to, o.where_key("leads_to"), "opening"));
    o.finish();
    ship.openings.push_back(op);
  }
}

// `flood_openings:` the openings water flows through in time (progressive flooding, cross-flooding ducts).
void read_flood_openings(MapReader& top, const std::string& path, Ship& ship) {
  YAML::Node os = top.child("flood_openings", false);
  if (!os) return;
  if (!os.IsSequence())
    throw InputError(io::where(path, os, "flood_openings"), "expected a list of openings",
                     "write `- name: ...`");
  std::set<std::string> names;
  for (std::size_t i = 0; i < os.size(); ++i) {
    MapReader o(os[i], path, "flood_openings[" + std::to_string(i) + "]");
    compartments::FloodOpening f;
    f.name = o.name("name");
    if (!names.insert(f.name).second)
      throw InputError(o.where_key("name"), "flood opening '" + f.name + "' is named twice",
                       "give each opening its own name");
    const std::string kind = o.optional_text("kind").value_or("open");
    if (kind == "open")
      f.kind = compartments::FloodOpeningKind::open;
    else if (kind == "door")
      f.kind = compartments::FloodOpeningKind::door;
    else if (kind == "cross_flooding")
      f.kind = compartments::FloodOpeningKind::cross_flooding;
    else
      throw InputError(o.where_key("kind"), "unknown flood opening kind '" + kind + "'",
                       "use open, door or cross_flooding");
    auto side = [&](const char* key) {
      const std::string n = o.text(key);
      if (n == "sea") return -1;
      return static_cast<int>(compartment_index(ship.compartments, n, o.where_key(key), "flood opening"));
    };
    f.from = side("from");
    f.to = side("to");
    if (f.from == f.to)
      throw InputError(o.where_key("to"), f.from < 0 ? "joins the sea to the sea" : "joins a room to itself",
                       "give two different sides");
    f.area_m2 = o.positive("area_m2");
    const auto p = o.numbers("position_m", 3);
    f.x_m = p[0];
    f.y_m = p[1];
    f.z_bottom_m = p[2];
    const double height = o.optional_number("height_m").value_or(0.0);
    if (height < 0.0)
      throw InputError(o.where_key("height_m"), "must not be negative", "give the opening's height, m");
    f.z_top_m = f.z_bottom_m + height;
    const auto cd = o.optional_number("discharge_coefficient");
    const bool has_k = o.has("loss_coefficients");
    if (cd && has_k)
      throw InputError(o.where_key("loss_coefficients"),
                       "give the discharge coefficient or the losses, not both",
                       "keep one: F = 1/√Σk replaces Cd");
    if (has_k) {
      double sum = 0.0;
      for (double k : o.numbers("loss_coefficients")) {
        if (!(k >= 0.0))
          throw InputError(o.where_key("loss_coefficients"), "a loss coefficient is negative",
                           "give k >= 0 (MSC.362(92) appendix 2)");
        sum += k;
      }
      try {
        f.discharge_coefficient = regulations::cross_flooding_reduction_factor(sum);
      } catch (const InputError& e) {
        throw InputError(o.where_key("loss_coefficients"), e.problem(), e.fix());
      }
    } else if (cd) {
      if (!(*cd > 0.0 && *cd <= 1.0))
        throw InputError(o.where_key("discharge_coefficient"), "outside (0, 1]",
                         "typical values are 0.6 to 0.8");
      f.discharge_coefficient = *cd;
    }
    if (f.kind == compartments::FloodOpeningKind::door) {
      f.collapse_head_m = o.positive("collapse_head_m");
    } else if (o.has("collapse_head_m")) {
      throw InputError(o.where_key("collapse_head_m"), "only a door gives way at a head",
                       "set kind: door, or remove the key");
    }
    o.finish();
    ship.flood_openings.push_back(f);
  }
}

}  // namespace

// `subdivision:` (docs/ship-file.md): zones, initial conditions (load cases by name), edition, sides,
// persons, wind and survival craft; the regulation validates what it needs.
// `subdivision.immersion_limits`: points that must stay dry (SOLAS II-1/7-2.5.2.2 and 7-2.5.3).
void read_immersion_limits(MapReader& r, const std::string& path, regulations::SubdivisionData& data) {
  const YAML::Node limits = r.child("immersion_limits", false);
  if (!limits) return;
  if (!limits.IsSequence())
    throw InputError(where(path, limits, "subdivision.immersion_limits"),
                     "expected a list of immersion limits",
                     "write `- {name: ..., stages: final, points_m: [[x, y, z], ...]}`");
  for (std::size_t i = 0; i < limits.size(); ++i) {
    MapReader l(limits[i], path, "subdivision.immersion_limits[" + std::to_string(i) + "]");
    regulations::ImmersionLimit lim;
    lim.name = l.name("name");
    for (const auto& earlier : data.immersion_limits)
      if (earlier.name == lim.name)
        throw InputError(l.where_key("name"), "immersion limit '" + lim.name + "' is defined twice",
                         "rename one");
    const std::string stages = l.text("stages");
    if (stages == "final")
      lim.stages = regulations::ImmersionStages::final_stage;
    else if (stages == "every")
      lim.stages = regulations::ImmersionStages::every_stage;
    else
      throw InputError(l.where_key("stages"), "unknown stages '" + stages + "'",
                       "use final (SOLAS II-1/7-2.5.2.2: evacuation routes on the bulkhead deck) or every "
                       "(7-2.5.3: escape hatches, controls, unclosed piping and ducts)");
    const YAML::Node pts = l.child("points_m");
    const std::string key = l.key_path("points_m");
    if (!pts.IsSequence() || pts.size() == 0)
      throw InputError(where(path, pts, key), "expected a non-empty list of points",
                       "write [[x, y, z], ...] in metres");
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const std::string at = key + "[" + std::to_string(k) + "]";
      if (!pts[k].IsSequence() || pts[k].size() != 3)
        throw InputError(where(path, pts[k], at), "expected a point [x, y, z]", "write [x, y, z] in metres");
      lim.points_m.emplace_back(l.to_number(pts[k][0], at), l.to_number(pts[k][1], at),
                                l.to_number(pts[k][2], at));
    }
    l.finish();
    data.immersion_limits.push_back(std::move(lim));
  }
}

void read_subdivision(MapReader& top, const std::string& path, const std::set<std::string>& names,
                      Ship& ship) {
  const YAML::Node sub = top.child("subdivision", false);
  if (!sub) return;
  const ShipInfo& info = ship.info;
  MapReader r(sub, path, "subdivision");
  SubdivisionSpec spec;
  regulations::SubdivisionData& data = spec.data;
  data.type = required_type(info, "subdivision:");
  data.ls_m = required_ls_m(info, "subdivision:");
  data.breadth_m = info.breadth_m;
  data.zones_x_m = r.numbers("zones_x_m");
  // The damage cases grow with the square of the zone count (every group of adjacent zones); SOLAS practice
  // is a few dozen zones.
  if (data.zones_x_m.size() > 201)
    throw InputError(r.where_key("zones_x_m"), "more than 200 damage zones",
                     "divide Ls into at most 200 zones (a few dozen is usual)");
  MapReader ic(r.child("initial_conditions"), path, "subdivision.initial_conditions");
  for (auto [key, target] :
       {std::pair<const char*, std::string*>{"ds", &spec.ds}, {"dp", &spec.dp}, {"dl", &spec.dl}}) {
    *target = ic.text(key);
    if (!names.count(*target))
      throw InputError(ic.where_key(key), "initial condition names unknown load case '" + *target + "'",
                       "name a load case defined under `loadcases:`");
  }
  ic.finish();
  if (auto e = r.optional_text("edition")) {
    if (*e == "2009")
      data.edition = regulations::Edition::solas2009;
    else if (*e == "2020")
      data.edition = regulations::Edition::solas2020;
    else
      throw InputError(r.where_key("edition"), "unknown edition '" + *e + "'", "use 2009 or 2020");
  }
  if (auto sd = r.optional_text("sides")) {
    if (*sd == "mean")
      data.sides = regulations::SideCombination::mean;
    else if (*sd == "worse")
      data.sides = regulations::SideCombination::worse;
    else
      throw InputError(r.where_key("sides"), "unknown choice '" + *sd + "'",
                       "use mean or worse (SOLAS II-1/7.5)");
  }
  auto count = [&](MapReader& m, const std::string& key) -> std::optional<int> {
    if (!m.has(key)) return std::nullopt;
    const int v = m.integer(key, 0);
    if (v < 0) throw InputError(m.where_key(key), "must not be negative", "give a number of persons");
    return v;
  };
  if (YAML::Node persons = r.child("persons", false)) {
    MapReader pm(persons, path, "subdivision.persons");
    data.persons_n1 = count(pm, "n1");
    data.persons_n2 = count(pm, "n2");
    if (!data.persons_n1 || !data.persons_n2)
      throw InputError(pm.where_key("n1"), "persons needs n1 and n2",
                       "give {n1: lifeboat places, n2: others}");
    pm.finish();
  }
  data.persons_on_board = count(r, "persons_on_board");
  data.passengers = count(r, "passengers");
  if (auto m = r.optional_number("survival_craft_moment_tm")) {
    if (*m < 0)
      throw InputError(r.where_key("survival_craft_moment_tm"), "must not be negative", "give t·m >= 0");
    data.survival_craft_moment_tm = *m;
  }
  if (YAML::Node wind = r.child("wind", false)) {
    MapReader w(wind, path, "subdivision.wind");
    data.lateral_area_m2 = w.positive("lateral_area_m2");
    data.lateral_area_lever_m = w.positive("lever_m");
    w.finish();
  }
  read_immersion_limits(r, path, data);
  r.finish();
  // The regulation's own checks (zones increasing and spanning Ls, persons for a passenger ship), with the
  // ship file's line of the subdivision section.
  try {
    data.validate();
  } catch (const InputError& e) {
    throw InputError(where(path, sub, e.where()), e.problem(), e.fix());
  }
  ship.subdivision = spec;
}

// `roll:`: the roll radius of gyration and the damping (ζ or B44(ω)) and added inertia A44(ω) tables, the
// bilge keels, the bilge form, and the amplitude and speed at which a computed damping is taken. Every key is
// optional: engine::ship_roll computes what is left out.
void read_roll(MapReader& top, const std::string& path, Ship& ship) {
  const YAML::Node rn = top.child("roll", false);
  if (!rn) return;
  MapReader r(rn, path, "roll");
  dynamics::RollProperties rp;
  if (r.has("kxx_m")) rp.kxx_m = r.positive("kxx_m");
  rp.zeta = r.optional_number("zeta");
  auto table = [&](const char* key, const char* values, dynamics::FrequencyTable* t) {
    if (YAML::Node tn = r.child(key, false)) {
      MapReader tr(tn, path, r.key_path(key));
      t->omega_rad_s = tr.numbers("omega_rad_s");
      t->value = tr.numbers(values);
      tr.finish();
      if (t->omega_rad_s.size() != t->value.size() || t->omega_rad_s.empty())
        throw InputError(tr.where_key(values), "needs one value per frequency", "give lists of equal length");
    }
  };
  table("added_inertia", "a44_t_m2", &rp.added_inertia_t_m2);
  table("damping", "b44_t_m2_per_s", &rp.damping_t_m2_per_s);
  if (YAML::Node bn = r.child("bilge_keels", false)) {
    MapReader br(bn, path, r.key_path("bilge_keels"));
    rp.bilge_keels.length_m = br.positive("length_m");
    rp.bilge_keels.height_m = br.positive("height_m");
    br.finish();
  }
  if (auto b = r.optional_text("bilge")) {
    if (*b == "sharp")
      rp.sharp_bilge = true;
    else if (*b != "round")
      throw InputError(r.where_key("bilge"), "unknown bilge form '" + printable_excerpt(*b) + "'",
                       "give round (the default) or sharp (the weather criterion's k = 0.7)");
  }
  if (auto a = r.optional_number("amplitude_deg")) rp.amplitude_deg = *a;
  if (auto v = r.optional_number("speed_m_s")) rp.speed_m_s = *v;
  r.finish();
  try {
    rp.validate();
  } catch (const InputError& e) {
    // Blame the key the check names (roll.zeta, roll.added_inertia, ...), at its line in the file.
    const std::string key = e.where().rfind("roll.", 0) == 0 ? e.where().substr(5) : "kxx_m";
    throw InputError(r.where_key(r.has(key) ? key : "kxx_m"), e.problem(), e.fix());
  }
  ship.roll = rp;
}

// `windage:` (top level): the lateral windage for the weather criterion, as a profile polygon or as an
// area with its centroid.
void read_windage(MapReader& top, const std::string& path, Ship& ship) {
  const YAML::Node wn = top.child("windage", false);
  if (!wn) return;
  MapReader w(wn, path, "windage");
  Windage out;
  out.where = where(path, wn, "windage");
  if (YAML::Node pn = w.child("profile_m", false)) {
    const std::string key = w.key_path("profile_m");
    if (!pn.IsSequence() || pn.size() < 3)
      throw InputError(where(path, pn, key), "the profile needs at least three [x, z] points",
                       "give the lateral profile above the waterline as [[x_m, z_m], ...]");
    if (pn.size() > 100000)
      throw InputError(where(path, pn, key), "more than 100000 profile points", "simplify the profile");
    for (std::size_t i = 0; i < pn.size(); ++i) {
      const YAML::Node pt = pn[i];
      const std::string k = key + "[" + std::to_string(i) + "]";
      if (!pt.IsSequence() || pt.size() != 2)
        throw InputError(where(path, pt, k), "each profile point is a pair [x_m, z_m]", "write [x, z]");
      out.profile_m.push_back({w.to_number(pt[0], k), w.to_number(pt[1], k)});
    }
    double a2 = 0.0;
    for (std::size_t i = 0; i < out.profile_m.size(); ++i) {
      const auto& p = out.profile_m[i];
      const auto& q = out.profile_m[(i + 1) % out.profile_m.size()];
      a2 += p[0] * q[1] - q[0] * p[1];
    }
    if (!(std::abs(a2) > 0))
      throw InputError(where(path, pn, key), "the profile encloses no area", "check the points");
    if (w.has("area_m2") || w.has("centroid_z_m"))
      throw InputError(w.where_key("area_m2"), "give either profile_m or area_m2 with centroid_z_m, not both",
                       "keep one windage description");
  } else {
    out.area_m2 = w.number("area_m2");
    if (!(out.area_m2 >= 0))
      throw InputError(w.where_key("area_m2"), "the windage area must be zero or positive", "give A in m²");
    out.centroid_z_m = w.number("centroid_z_m");
  }
  w.finish();
  ship.windage = std::move(out);
}

namespace {
Ship load_ship_yaml(const std::string& path);
}  // namespace

Ship load_ship(const std::string& path) {
  return with_yaml_errors(path, [&] { return load_ship_yaml(path); });
}

namespace {
Ship load_ship_yaml(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "ship file does not exist", "check the path");
  const YAML::Node root = io::load_yaml_file(path, "ship file");
  if (!root || root.IsNull())
    throw InputError(path, "the ship file is empty", "see examples/box-barge/ship.yaml");
  MapReader top(root, path, "");
  const fs::path dir = fs::path(path).parent_path();

  MapReader s(top.child("ship"), path, "ship");
  ShipInfo info;
  info.name = s.name("name");
  info.where = io::where(path, top.child("ship"), "ship");
  if (const auto type = s.optional_text("type")) {
    if (*type == "cargo")
      info.type = ShipType::cargo;
    else if (*type == "passenger")
      info.type = ShipType::passenger;
    else
      throw InputError(s.where_key("type"), "unknown ship type '" + *type + "'", "use cargo or passenger");
  }
  info.subdivision_length_m = s.optional_positive("subdivision_length_m");
  info.breadth_m = s.positive("breadth_m");
  hull::Environment env;
  if (auto rho = s.optional_positive("water_density_t_per_m3")) env.water_density_t_per_m3 = *rho;
  s.finish();

  HullSource hs = read_hull(top, path, dir);
  std::vector<std::string> warnings;
  if (hs.repair) warnings.push_back(repair_summary(*hs.repair));
  hull::Hull hull = [&] {
    try {
      return hull::make_hull(std::move(hs.mesh), hs.particulars, hs.source, &warnings);
    } catch (const MeshError& e) {
      if (!hs.repair) throw;
      throw MeshError(e.where(),
                      "after `repair: true`, " + e.problem() + " (" + repair_summary(*hs.repair) + ")",
                      "the defects left are beyond an automatic repair: repair the mesh in the design tool");
    }
  }();

  // B and Ls within a factor of two of the hull's own breadth and length: a larger difference is a wrong
  // number or a wrong unit (p and the b/B of every side damage hang on them), not a definition question,
  // which hull_plausibility_warnings takes up for smaller differences.
  const double hull_breadth = hull.box_max().y() - hull.box_min().y();
  const double hull_length = hull.box_max().x() - hull.box_min().x();
  if (!(info.breadth_m >= 0.5 * hull_breadth && info.breadth_m <= 2.0 * hull_breadth))
    throw InputError(
        io::where(path, top.child("ship")["breadth_m"], "ship.breadth_m"),
        "B = " + short_number(info.breadth_m) + " m is not within a factor of two of the hull's breadth (" +
            short_number(hull_breadth) + " m)",
        "give the greatest moulded breadth at or below the deepest subdivision draught, in metres");
  if (info.subdivision_length_m &&
      !(*info.subdivision_length_m >= 0.5 * hull_length && *info.subdivision_length_m <= 2.0 * hull_length))
    throw InputError(io::where(path, top.child("ship")["subdivision_length_m"], "ship.subdivision_length_m"),
                     "Ls = " + short_number(*info.subdivision_length_m) +
                         " m is not within a factor of two of the hull's length (" +
                         short_number(hull_length) + " m)",
                     "give the subdivision length of SOLAS II-1/2.1 in metres");

  Ship ship{path, info, env,          std::move(hull), hs.description, {}, {},
            {},   {},   std::nullopt, std::nullopt,    std::nullopt,   {}, {},
            {},   {}};
  ship.warnings = std::move(warnings);
  const std::size_t hull_repairs = hs.repair ? 1 : 0;
  if (hs.repair) ship.mesh_repairs.push_back(std::move(*hs.repair));
  read_compartments(top, path, hs.frame, ship);
  for (std::size_t i = hull_repairs; i < ship.mesh_repairs.size(); ++i)
    ship.warnings.push_back(repair_summary(ship.mesh_repairs[i]));
  read_loadcases(top, path, ship);
  read_damage_cases(top, path, ship);
  read_openings(top, path, ship);
  read_flood_openings(top, path, ship);
  std::set<std::string> names;
  for (const auto& lc : ship.loadcases) names.insert(lc.name);

  read_subdivision(top, path, names, ship);
  read_roll(top, path, ship);
  read_windage(top, path, ship);
  top.finish();
  for (auto& w : hull_plausibility_warnings(ship)) ship.warnings.push_back(std::move(w));
  return ship;
}
}  // namespace

}  // namespace floodline::io
