#include "floodline/engine/study.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <unordered_map>

#include "floodline/base/error.hpp"
#include "floodline/base/fingerprint.hpp"
#include "floodline/base/parallel.hpp"
#include "floodline/engine/analysis.hpp"

namespace floodline::engine {

const char* to_string(PlaneKind k) {
  switch (k) {
    case PlaneKind::transverse_bulkhead:
      return "transverse_bulkhead";
    case PlaneKind::longitudinal_bulkhead:
      return "longitudinal_bulkhead";
    case PlaneKind::deck:
      return "deck";
  }
  return "?";
}

namespace {

constexpr double kOnPlane_m = 1e-6;  // a face this close to the plane lies on it

std::string show(double v) {
  std::ostringstream o;
  o.precision(10);
  o << v;
  return o.str();
}

std::string label(const StudyParameter& p) {
  return "study parameter '" + p.name + "'";
}

std::string at_value(const StudyParameter& p, double v) {
  return "parameter '" + p.name + "' = " + show(v) + " m";
}

bool near(double a, double b) {
  return std::abs(a - b) <= kOnPlane_m;
}

// The coordinate a plane of this kind fixes: x for a transverse bulkhead, z for a deck, |y| for a
// longitudinal bulkhead (it lies on both sides).
double plane_coordinate(PlaneKind k, const Eigen::Vector3d& v) {
  return k == PlaneKind::transverse_bulkhead ? v.x() : k == PlaneKind::deck ? v.z() : std::abs(v.y());
}

// The vertices of the mesh's triangles lying on the parameter's plane (every corner within kOnPlane_m of
// it, on one side for a longitudinal bulkhead), each once, in increasing order.
std::vector<std::int32_t> vertices_on_plane(const hull::TriangleMesh& mesh, const StudyParameter& p) {
  auto on = [&](const Eigen::Vector3d& v, double side) {
    return p.kind == PlaneKind::longitudinal_bulkhead ? near(v.y(), side * p.base_m)
                                                      : near(plane_coordinate(p.kind, v), p.base_m);
  };
  std::vector<char> taken(mesh.vertices.size(), 0);
  for (const auto& t : mesh.triangles)
    for (double side : {1.0, -1.0}) {
      if (std::all_of(t.begin(), t.end(), [&](std::int32_t i) { return on(mesh.vertices[i], side); }))
        for (std::int32_t i : t) taken[static_cast<std::size_t>(i)] = 1;
      if (p.kind != PlaneKind::longitudinal_bulkhead) break;
    }
  std::vector<std::int32_t> out;
  for (std::size_t i = 0; i < taken.size(); ++i)
    if (taken[i]) out.push_back(static_cast<std::int32_t>(i));
  return out;
}

// Moves a mesh compartment's vertices on the plane of `p` to `value` (a longitudinal bulkhead's on each
// side to its side), the rest staying. The order of the vertices along the plane's axis is kept, so no
// triangle turns over: a vertex off the plane lying between its base position and the new one would fold
// the mesh, and is an error naming it. (Whatever else the move breaks, the carving's validation of the
// moved mesh finds: it intersects itself.)
void move_mesh_face(hull::TriangleMesh& mesh, const std::vector<std::int32_t>& on_plane,
                    const StudyParameter& p, double value, const std::string& compartment) {
  std::vector<char> moving(mesh.vertices.size(), 0);
  bool port = false, starboard = false;  // the sides a longitudinal bulkhead's face is on
  for (std::int32_t i : on_plane) {
    moving[static_cast<std::size_t>(i)] = 1;
    (mesh.vertices[static_cast<std::size_t>(i)].y() < 0 ? starboard : port) = true;
  }
  const double lo = std::min(p.base_m, value) - kOnPlane_m, hi = std::max(p.base_m, value) + kOnPlane_m;
  for (std::size_t j = 0; j < mesh.vertices.size(); ++j) {
    if (moving[j]) continue;
    const Eigen::Vector3d& v = mesh.vertices[j];
    if (p.kind == PlaneKind::longitudinal_bulkhead && !(v.y() < 0 ? starboard : port))
      continue;  // on the other side, where the mesh has no face on the plane
    const double c = plane_coordinate(p.kind, v);
    if (c >= lo && c <= hi)
      throw InputError(at_value(p, value),
                       "compartment '" + compartment + "' is a mesh with a vertex at (" + show(v.x()) + ", " +
                           show(v.y()) + ", " + show(v.z()) + ") m, off its face on the plane and between " +
                           show(p.base_m) + " m and " + show(value) +
                           " m: moving the face there would fold the mesh",
                       "narrow the parameter's range_m, or give the compartment as a box");
  }
  for (std::int32_t i : on_plane) {
    Eigen::Vector3d& v = mesh.vertices[static_cast<std::size_t>(i)];
    switch (p.kind) {
      case PlaneKind::transverse_bulkhead:
        v.x() = value;
        break;
      case PlaneKind::deck:
        v.z() = value;
        break;
      case PlaneKind::longitudinal_bulkhead:
        v.y() = v.y() < 0 ? -value : value;
        break;
    }
  }
}

}  // namespace

PlaneMembers plane_members(const Ship& ship, const StudyParameter& p) {
  const std::string where = p.where.empty() ? label(p) : p.where;
  PlaneMembers m;
  const std::vector<double>* zones = ship.subdivision ? &ship.subdivision->data.zones_x_m : nullptr;
  double x_lo = -std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  if (p.kind == PlaneKind::longitudinal_bulkhead) {
    if (!(p.base_m > 0))
      throw InputError(where,
                       "a longitudinal bulkhead lies at |y| = y_m > 0 (both sides); got " + show(p.base_m),
                       "give the distance of the bulkhead from the centreline");
    if (p.first_zone != 0 || p.last_zone != 0) {
      if (!zones)
        throw InputError(where, "zones of a longitudinal bulkhead need the ship's subdivision zones",
                         "add subdivision.zones_x_m to the ship file, or leave out `zones`");
      const int count = static_cast<int>(zones->size()) - 1;
      if (p.first_zone < 1 || p.last_zone < p.first_zone || p.last_zone > count)
        throw InputError(where,
                         "zones [" + std::to_string(p.first_zone) + ", " + std::to_string(p.last_zone) +
                             "] are not zones of the ship (1 to " + std::to_string(count) + ")",
                         "give [first, last] with 1 <= first <= last <= " + std::to_string(count));
      x_lo = (*zones)[static_cast<std::size_t>(p.first_zone - 1)];
      x_hi = (*zones)[static_cast<std::size_t>(p.last_zone)];
    }
  }
  for (std::size_t i = 0; i < ship.compartments.size(); ++i) {
    const compartments::Compartment& c = ship.compartments[i];
    if (c.from_mesh()) {
      // Within the zones by what the hull holds of it: a mesh is often drawn past the shell or the ends.
      if (p.kind == PlaneKind::longitudinal_bulkhead &&
          (c.bounds.x_m[0] < x_lo - kOnPlane_m || c.bounds.x_m[1] > x_hi + kOnPlane_m))
        continue;  // outside its zones
      std::vector<std::int32_t> on = vertices_on_plane(*c.own_mesh, p);
      if (!on.empty()) m.mesh_vertices.push_back({i, std::move(on)});
      continue;
    }
    const compartments::Box& r = c.region;
    auto add = [&](BoxFace f, bool on) {
      if (on) m.faces.push_back({i, f});
    };
    switch (p.kind) {
      case PlaneKind::transverse_bulkhead:
        add(BoxFace::x_min, near(r.x_m[0], p.base_m));
        add(BoxFace::x_max, near(r.x_m[1], p.base_m));
        break;
      case PlaneKind::deck:
        add(BoxFace::z_min, near(r.z_m[0], p.base_m));
        add(BoxFace::z_max, near(r.z_m[1], p.base_m));
        break;
      case PlaneKind::longitudinal_bulkhead: {
        if (r.x_m[0] < x_lo - kOnPlane_m || r.x_m[1] > x_hi + kOnPlane_m) break;  // outside its zones
        for (BoxFace f : {BoxFace::y_min, BoxFace::y_max}) {
          const double y = f == BoxFace::y_min ? r.y_m[0] : r.y_m[1];
          add(f, near(std::abs(y), p.base_m));
        }
        break;
      }
    }
  }
  if (p.kind == PlaneKind::transverse_bulkhead && zones)
    for (std::size_t k = 0; k < zones->size(); ++k)
      if (near((*zones)[k], p.base_m)) {
        if (k == 0 || k + 1 == zones->size())
          throw InputError(
              where, "x = " + show(p.base_m) + " m is a terminal of the subdivision length Ls",
              "a study moves the bulkheads between the terminals; Ls stays as the ship gives it");
        m.zone_limit = static_cast<int>(k);
      }
  if (m.faces.empty() && m.mesh_vertices.empty() && m.zone_limit < 0)
    throw InputError(where,
                     std::string("no compartment face") +
                         (p.kind == PlaneKind::transverse_bulkhead ? " or zone limit" : "") +
                         " lies on the " + to_string(p.kind) + " at " +
                         (p.kind == PlaneKind::transverse_bulkhead     ? "x"
                          : p.kind == PlaneKind::longitudinal_bulkhead ? "|y|"
                                                                       : "z") +
                         " = " + show(p.base_m) + " m",
                     "give the plane where the base ship's compartments have a face (within 1e-6 m)");
  return m;
}

// ---- CarvingCache

struct CarvingCache::Impl {
  std::size_t max_bytes;
  mutable std::mutex mutex;  // guards everything below
  std::unordered_map<Fingerprint::Value, std::shared_ptr<const compartments::Compartment>, FingerprintHash>
      entries;
  std::size_t bytes = 0;
  std::uint64_t hits = 0, misses = 0;
};

CarvingCache::CarvingCache(std::size_t max_bytes) : impl_(std::make_unique<Impl>()) {
  impl_->max_bytes = max_bytes;
}
CarvingCache::~CarvingCache() = default;
std::size_t CarvingCache::size() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->entries.size();
}
std::size_t CarvingCache::bytes() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->bytes;
}
std::uint64_t CarvingCache::hits() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->hits;
}
std::uint64_t CarvingCache::misses() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->misses;
}

namespace {

// A mesh's vertices and triangles, in order.
void add_mesh(Fingerprint& f, const hull::TriangleMesh& m) {
  f.word(m.vertices.size());
  for (const Eigen::Vector3d& v : m.vertices)
    for (int k = 0; k < 3; ++k) f.number(v[k]);
  f.word(m.triangles.size());
  for (const auto& t : m.triangles)
    for (std::int32_t i : t) f.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(i)));
}

// What carve_compartment reads of the hull: its mesh and particulars (the moment tree is built from them).
Fingerprint hull_mesh_fingerprint(const hull::Hull& h) {
  Fingerprint f;
  add_mesh(f, h.mesh());
  const hull::HullParticulars& p = h.particulars();
  for (double v : {p.length_m, p.breadth_m, p.depth_m, p.x_reference_m}) f.number(v);
  return f;
}

// The rest of what it reads: the definition's name, type and box, or its own mesh (the permeability is the
// ship file's, set afterwards).
Fingerprint::Value carving_key(const Fingerprint& hull, const compartments::CompartmentDefinition& d) {
  Fingerprint f = hull;
  f.text(d.name);
  f.word(static_cast<std::uint64_t>(d.type));
  f.word(d.mesh ? 1 : 0);
  if (d.mesh) {
    add_mesh(f, *d.mesh);
  } else {
    for (const auto* r : {&d.region.x_m, &d.region.y_m, &d.region.z_m}) {
      f.number((*r)[0]);
      f.number((*r)[1]);
    }
  }
  return f.value();
}

// The heap a carved compartment holds, counted against CarvingCache's bound.
std::size_t compartment_bytes(const compartments::Compartment& c) {
  const hull::Hull& g = c.geometry;
  return sizeof(c) + c.name.capacity() + g.mesh().vertices.size() * sizeof(Eigen::Vector3d) +
         g.mesh().triangles.size() * sizeof(std::array<std::int32_t, 3>) +
         g.nodes().size() * sizeof(hull::detail::MomentNode) +
         g.node_moments().size() * sizeof(hull::detail::SurfaceMoments) +
         g.corners().size() * sizeof(hull::detail::TriangleCorners) +
         g.face_edges().size() * sizeof(hull::detail::FaceEdge) +
         g.midship_section().size() * sizeof(hull::detail::SectionSegment) +
         (c.own_mesh ? c.own_mesh->vertices.size() * sizeof(Eigen::Vector3d) +
                           c.own_mesh->triangles.size() * sizeof(std::array<std::int32_t, 3>)
                     : 0);
}

std::shared_ptr<const compartments::Compartment> find_carving(CarvingCache& cache,
                                                              const Fingerprint::Value& key) {
  CarvingCache::Impl& c = cache.impl();
  const std::lock_guard<std::mutex> lock(c.mutex);
  const auto it = c.entries.find(key);
  if (it == c.entries.end()) return nullptr;
  ++c.hits;
  return it->second;
}

// What an entry of CarvingCache::Impl::entries costs beside its compartment: the map's node (the key, the
// pointer, a word each for the link to the next node and the cached hash), a word for its bucket's slot,
// and the rest of make_shared's block (a virtual table pointer and two 4-byte counts: two words).
constexpr std::size_t kEntryBytes =
    sizeof(Fingerprint::Value) + sizeof(std::shared_ptr<const compartments::Compartment>) + 5 * sizeof(void*);

// A new carving, kept while the cache is within its bound.
void keep_carving(CarvingCache& cache, const Fingerprint::Value& key,
                  const std::shared_ptr<const compartments::Compartment>& carved) {
  const std::size_t size = compartment_bytes(*carved) + kEntryBytes;
  CarvingCache::Impl& c = cache.impl();
  const std::lock_guard<std::mutex> lock(c.mutex);
  ++c.misses;
  if (c.bytes + size <= c.max_bytes && c.entries.emplace(key, carved).second) c.bytes += size;
}

}  // namespace

Ship apply_study(const Ship& base, const std::vector<StudyParameter>& parameters,
                 const std::vector<double>& values, KeepTanks keep, CarvingCache* carvings, int threads) {
  if (values.size() != parameters.size())
    throw InputError(
        "study",
        "expected " + std::to_string(parameters.size()) + " values, got " + std::to_string(values.size()),
        "give one value per parameter");
  Ship s = base;
  std::vector<char> changed(s.compartments.size(), 0);
  std::vector<std::string> changed_by(s.compartments.size());
  std::vector<std::optional<hull::TriangleMesh>> moved_meshes(s.compartments.size());  // own meshes moved
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const StudyParameter& p = parameters[k];
    const double v = values[k];
    if (!std::isfinite(v) || v < p.lower_m - 1e-12 || v > p.upper_m + 1e-12)
      throw InputError(
          p.where.empty() ? label(p) : p.where,
          at_value(p, v) + " lies outside its range [" + show(p.lower_m) + ", " + show(p.upper_m) + "] m",
          "give a value within range_m");
    const PlaneMembers m = plane_members(base, p);
    for (const auto& [i, f] : m.faces) {
      double& face = box_face(s.compartments[i].region, f);
      compartments::Box base_box = base.compartments[i].region;
      const double base_face = box_face(base_box, f);
      const double moved = p.kind == PlaneKind::longitudinal_bulkhead && base_face < 0 ? -v : v;
      // A face that stays where the base ship has it changes nothing: the compartment keeps the base's
      // carving (carving again would give the same mesh, bit for bit, at the cost of a CGAL corefinement).
      if (moved == base_face) continue;
      face = moved;
      changed[i] = 1;
      changed_by[i] = at_value(p, v);
    }
    for (const auto& [i, on_plane] : m.mesh_vertices) {
      if (v == p.base_m) continue;  // as a box face left where it is: the base's carving stands
      std::optional<hull::TriangleMesh>& mesh = moved_meshes[i];
      if (!mesh) mesh = *s.compartments[i].own_mesh;
      move_mesh_face(*mesh, on_plane, p, v, s.compartments[i].name);
      changed[i] = 1;
      changed_by[i] = at_value(p, v);
    }
    if (m.zone_limit >= 0) {
      std::vector<double>& z = s.subdivision->data.zones_x_m;
      z[static_cast<std::size_t>(m.zone_limit)] = v;
      for (std::size_t j = 1; j < z.size(); ++j)
        if (!(z[j] > z[j - 1]))
          throw InputError(p.where.empty() ? label(p) : p.where,
                           at_value(p, v) + " puts zone limit " + std::to_string(j + 1) + " (" + show(z[j]) +
                               " m) at or aft of the one before (" + show(z[j - 1]) + " m)",
                           "keep the bulkhead between its neighbours: narrow range_m");
    }
  }
  // Vanishing compartments, then carving, then overlaps: each a clear error naming what moved it.
  for (std::size_t i = 0; i < s.compartments.size(); ++i) {
    if (!changed[i] || moved_meshes[i]) continue;  // a mesh that would turn over is refused as it moves
    const compartments::Box& r = s.compartments[i].region;
    const char* axis[3] = {"x", "y", "z"};
    const std::array<double, 2>* ranges[3] = {&r.x_m, &r.y_m, &r.z_m};
    for (int a = 0; a < 3; ++a)
      if (!((*ranges[a])[1] > (*ranges[a])[0]))
        throw InputError(changed_by[i],
                         "compartment '" + s.compartments[i].name + "' would vanish: its " + axis[a] +
                             " range becomes [" + show((*ranges[a])[0]) + ", " + show((*ranges[a])[1]) +
                             "] m",
                         "narrow the parameter's range_m so the compartment keeps a positive size");
  }
  // The changed compartments carved (or taken from `carvings`), each into its own slot on its own CGAL
  // objects, so the result is the same for any thread count; the first failing one in compartment order is
  // the error, as in a loop (parallel_for).
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < s.compartments.size(); ++i)
    if (changed[i]) todo.push_back(i);
  const std::optional<Fingerprint> hull_key =
      carvings && !todo.empty() ? std::optional<Fingerprint>(hull_mesh_fingerprint(s.hull)) : std::nullopt;
  std::vector<std::shared_ptr<const compartments::Compartment>> carved(todo.size());
  parallel_for(todo.size(), threads, [&](std::size_t k) {
    const std::size_t i = todo[k];
    const compartments::Compartment& old = s.compartments[i];
    compartments::CompartmentDefinition d;
    d.name = old.name;
    d.region = old.region;
    d.mesh = moved_meshes[i];
    d.type = old.type;
    d.where = changed_by[i] + ", compartment '" + old.name + "'";
    const std::optional<Fingerprint::Value> key =
        carvings ? std::optional(carving_key(*hull_key, d)) : std::nullopt;
    if (key && (carved[k] = find_carving(*carvings, *key))) return;
    try {
      carved[k] =
          std::make_shared<const compartments::Compartment>(compartments::carve_compartment(s.hull, d));
    } catch (const InputError& e) {
      throw InputError(changed_by[i], e.problem(), e.fix());
    }
    if (key) keep_carving(*carvings, *key, carved[k]);
  });
  for (std::size_t k = 0; k < todo.size(); ++k) {
    compartments::Compartment& old = s.compartments[todo[k]];
    compartments::Compartment fresh = *carved[k];
    fresh.permeability = old.permeability;  // as the ship file resolved it
    old = std::move(fresh);
  }
  for (std::size_t i = 0; i < s.compartments.size(); ++i) {
    if (!changed[i]) continue;
    for (std::size_t j = 0; j < s.compartments.size(); ++j) {
      if (j == i || (changed[j] && j < i)) continue;
      const compartments::Compartment& a = s.compartments[i];
      const compartments::Compartment& b = s.compartments[j];
      // A mesh compartment's region is only its mesh's extent: the carved pieces are what overlap.
      const double v = a.from_mesh() || b.from_mesh()
                           ? compartments::overlap_volume_m3(a, b)
                           : compartments::overlap_volume_m3(s.hull, a.region, b.region);
      if (v > 1e-3)
        throw InputError(changed_by[i],
                         "compartment '" + a.name + "' would overlap '" + b.name + "' by " + show(v) + " m³",
                         "move the faces that bound both together, or narrow the parameter's range_m");
    }
  }
  // Tank contents of the changed compartments, resolved as the ship file's reader would.
  for (std::size_t l = 0; l < s.loadcases.size(); ++l) {
    LoadCase& lc = s.loadcases[l];
    const LoadCase& blc = base.loadcases[l];
    for (std::size_t t = 0; t < lc.condition.tanks.size(); ++t) {
      compartments::TankFill& f = lc.condition.tanks[t];
      if (!changed[f.tank]) continue;
      const compartments::Compartment& tank = s.compartments[f.tank];
      const double old_capacity = base.compartments[f.tank].volume_m3;
      const double old_volume = blc.condition.tanks[t].volume_m3;
      TankFillSpec spec =
          t < lc.fills.size() ? lc.fills[t] : TankFillSpec{compartments::FillKind::volume_m3, old_volume};
      const std::string where =
          changed_by[f.tank] + ", tank '" + tank.name + "' in load case '" + lc.name + "'";
      if (keep == KeepTanks::volume) {
        spec = {compartments::FillKind::volume_m3, old_volume};
        if (old_volume > tank.volume_m3 * (1.0 + 1e-12))
          throw InputError(where,
                           "the tank would hold " + show(old_volume) + " m³ but its capacity becomes " +
                               show(tank.volume_m3) + " m³",
                           "keep fills as fractions (keep: fraction), or narrow the parameter's range_m");
      } else if (spec.kind != compartments::FillKind::fraction) {
        spec = {compartments::FillKind::volume_m3, old_volume / old_capacity * tank.volume_m3};
      }
      f.volume_m3 = compartments::tank_fill_volume_m3(tank, spec.kind, spec.value, where);
      if (t < lc.fills.size()) lc.fills[t] = spec;
    }
    resolve_totals(s, lc);
  }
  return s;
}

std::vector<double> base_values(const std::vector<StudyParameter>& parameters) {
  std::vector<double> v;
  for (const auto& p : parameters) v.push_back(p.base_m);
  return v;
}

std::vector<std::vector<double>> sweep_points(const std::vector<StudyParameter>& parameters,
                                              const SweepSpec& sweep) {
  auto index_of = [&](const std::string& name) {
    for (std::size_t k = 0; k < parameters.size(); ++k)
      if (parameters[k].name == name) return k;
    std::string known;
    for (const auto& p : parameters) known += (known.empty() ? "" : ", ") + p.name;
    throw InputError(sweep.where, "'" + name + "' is not a parameter of the study", "use one of: " + known);
  };
  const std::vector<double> base = base_values(parameters);
  std::vector<std::vector<double>> points;
  switch (sweep.kind) {
    case SweepSpec::Kind::grid: {
      std::vector<std::pair<std::size_t, int>> axes;
      std::uint64_t total = 1;
      for (const auto& [name, n] : sweep.grid) {
        if (n < 1 || n > 100000)
          throw InputError(sweep.where,
                           "grid count for '" + name + "' must lie in 1..100 000, got " + std::to_string(n),
                           "give the number of points over the parameter's range");
        axes.push_back({index_of(name), n});
        total *= static_cast<std::uint64_t>(n);
        if (total > 10000000)
          throw InputError(sweep.where, "the grid has more than 10 000 000 points",
                           "use fewer points per parameter, or a Latin hypercube (lhs)");
      }
      std::vector<int> at(axes.size(), 0);
      for (std::uint64_t q = 0; q < total; ++q) {
        std::vector<double> v = base;
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const StudyParameter& p = parameters[axes[a].first];
          const int n = axes[a].second;
          v[axes[a].first] = n == 1 ? p.base_m
                                    : p.lower_m + (p.upper_m - p.lower_m) * static_cast<double>(at[a]) /
                                                      static_cast<double>(n - 1);
        }
        points.push_back(std::move(v));
        for (std::size_t a = axes.size(); a-- > 0;) {  // the last parameter of the grid varies fastest
          if (++at[a] < axes[a].second) break;
          at[a] = 0;
        }
      }
      break;
    }
    case SweepSpec::Kind::list:
      for (const auto& entry : sweep.list) {
        std::vector<double> v = base;
        for (const auto& [name, value] : entry) {
          const std::size_t k = index_of(name);
          const StudyParameter& p = parameters[k];
          if (!std::isfinite(value) || value < p.lower_m || value > p.upper_m)
            throw InputError(sweep.where,
                             at_value(p, value) + " lies outside its range [" + show(p.lower_m) + ", " +
                                 show(p.upper_m) + "] m",
                             "give values within range_m");
          v[k] = value;
        }
        points.push_back(std::move(v));
      }
      break;
    case SweepSpec::Kind::lhs: {
      if (sweep.lhs_samples < 1 || sweep.lhs_samples > 10000000)
        throw InputError(sweep.where, "lhs samples must lie in 1..10 000 000",
                         "e.g. {samples: 200, seed: 1}");
      const std::size_t n = static_cast<std::size_t>(sweep.lhs_samples);
      // std::mt19937_64's output is fixed by the standard; the distributions are not, so the mapping to
      // [0, 1) and the shuffle are done here (the same points on every platform).
      std::mt19937_64 rng(sweep.lhs_seed);
      auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
      points.assign(n, base);
      for (std::size_t k = 0; k < parameters.size(); ++k) {
        std::vector<std::size_t> strata(n);
        for (std::size_t i = 0; i < n; ++i) strata[i] = i;
        for (std::size_t i = n; i-- > 1;)
          std::swap(strata[i], strata[static_cast<std::size_t>(rng() % (i + 1))]);
        const StudyParameter& p = parameters[k];
        for (std::size_t i = 0; i < n; ++i)
          points[i][k] = p.lower_m + (p.upper_m - p.lower_m) * (static_cast<double>(strata[i]) + unit()) /
                                         static_cast<double>(n);
      }
      break;
    }
  }
  return points;
}

StudyPoint evaluate_variant(const Ship& base, const std::vector<StudyParameter>& parameters,
                            const std::vector<double>& values, KeepTanks keep,
                            regulations::FloodingCache* cache, const regulations::IndexOptions& options,
                            CarvingCache* carvings) {
  const auto start = std::chrono::steady_clock::now();
  StudyPoint pt;
  pt.values = values;
  std::optional<Ship> variant;
  try {
    variant = apply_study(base, parameters, values, keep, carvings, options.threads);
  } catch (const InputError& e) {
    pt.valid = false;
    pt.message = e.where() + ": " + e.problem();
  }
  if (variant) {
    regulations::IndexOptions o = options;
    o.cache = cache;
    const regulations::IndexResult r = subdivision_index(*variant, std::nullopt, o);
    pt.status = r.status;
    pt.message = r.message;
    pt.attained_index = r.attained_index;
    pt.required_index = r.required_index;
    for (int k = 0; k < 3; ++k) {
      pt.partial[k] = r.partial[k].index;
      pt.floor[k] = r.partial[k].floor;
    }
    pt.passes = r.status == regulations::IndexStatus::computed && r.passes;
    pt.reason = r.reason;
    pt.evaluations = r.evaluations;
    pt.evaluations_reused = r.evaluations_reused;
  }
  pt.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return pt;
}

namespace {

struct OptimiseProblem {
  const Ship* base;
  const Study* study;
  regulations::FloodingCache* cache;
  CarvingCache* carvings;
  const regulations::IndexOptions* options;
  const std::function<void(const StudyPoint&)>* on_point;
  std::size_t objective_parameter = 0;
  OptimiseResult* result;
  bool have_best = false;
  double best_objective = 0.0;
};

bool feasible(const StudyPoint& p) {
  return p.valid && p.status == regulations::IndexStatus::computed && p.passes;
}

StudyPoint run_point(OptimiseProblem& pb, const double* x) {
  const std::vector<double> values(x, x + pb.study->parameters.size());
  StudyPoint p = evaluate_variant(*pb.base, pb.study->parameters, values, pb.study->keep, pb.cache,
                                  *pb.options, pb.carvings);
  pb.result->history.push_back(p);
  if (*pb.on_point) (*pb.on_point)(p);
  return p;
}

double value_objective(OptimiseProblem& pb, const StudyPoint& p) {
  const double v = p.values[pb.objective_parameter];
  return pb.study->optimise->objective == Objective::maximise_parameter ? -v : v;
}

void consider(OptimiseProblem& pb, const StudyPoint& p, double objective) {
  const bool ok = pb.study->optimise->subject_to_passes
                      ? feasible(p)
                      : p.valid && p.status == regulations::IndexStatus::computed;
  if (!ok) return;
  if (!pb.have_best || objective < pb.best_objective) {
    pb.have_best = true;
    pb.best_objective = objective;
    pb.result->best = p;
  }
}

// BOBYQA (no constraints): maximise A, or move one parameter as far as it goes.
double objective_free(unsigned, const double* x, double*, void* data) {
  OptimiseProblem& pb = *static_cast<OptimiseProblem*>(data);
  const StudyPoint p = run_point(pb, x);
  const bool computed = p.valid && p.status == regulations::IndexStatus::computed;
  double f;
  if (pb.study->optimise->objective == Objective::maximise_attained_index)
    f = computed ? -p.attained_index : 1.0;  // an impossible variant is worse than any index
  else
    f = value_objective(pb, p) + (computed ? 0.0 : 1e6);
  consider(pb, p, f);
  return f;
}

// COBYLA: the objective, with `passes` as constraints c(x) ≤ 0.
double objective_constrained(unsigned, const double* x, double*, void* data) {
  OptimiseProblem& pb = *static_cast<OptimiseProblem*>(data);
  const StudyPoint p = run_point(pb, x);
  const double f = pb.study->optimise->objective == Objective::maximise_attained_index
                       ? (p.valid && p.status == regulations::IndexStatus::computed ? -p.attained_index : 1.0)
                       : value_objective(pb, p);
  consider(pb, p, f);
  return f;
}

// Reg. 6: A ≥ R and each partial index ≥ its floor; the worst shortfall (positive: fails).
double shortfall(const StudyPoint& p) {
  if (!p.valid || p.status != regulations::IndexStatus::computed) return 1.0;
  double c = p.required_index - p.attained_index;
  for (int k = 0; k < 3; ++k) c = std::max(c, p.floor[k] - p.partial[k]);
  return c;
}

double constraint_passes(unsigned n, const double* x, double*, void* data) {
  OptimiseProblem& pb = *static_cast<OptimiseProblem*>(data);
  // COBYLA asks for the objective and the constraint at each x: the point is already in the history.
  for (auto it = pb.result->history.rbegin(); it != pb.result->history.rend(); ++it)
    if (std::equal(it->values.begin(), it->values.end(), x, x + n)) return shortfall(*it);
  return shortfall(run_point(pb, x));
}

}  // namespace

OptimiseResult optimise_study(const Ship& base, const Study& study, regulations::FloodingCache* cache,
                              const regulations::IndexOptions& options,
                              const std::function<void(const StudyPoint&)>& on_point,
                              CarvingCache* carvings) {
  if (!study.optimise)
    throw InputError("study", "has no `optimise:` section", "add optimise: {maximise: attained_index}");
  const OptimiseSpec& o = *study.optimise;
  const std::size_t n = study.parameters.size();
  if (n == 0)
    throw InputError("study.parameters", "no parameters to optimise", "give at least one parameter");
  if (o.max_evaluations < 1 || o.max_evaluations > 100000)
    throw InputError(o.where, "max_evaluations must lie in 1..100 000", "the default is 60");
  OptimiseResult result;
  OptimiseProblem pb{&base, &study, cache, carvings, &options, &on_point, 0, &result, false, 0.0};
  if (o.objective != Objective::maximise_attained_index) {
    bool found = false;
    for (std::size_t k = 0; k < n; ++k)
      if (study.parameters[k].name == o.parameter) {
        pb.objective_parameter = k;
        found = true;
      }
    if (!found)
      throw InputError(o.where, "'" + o.parameter + "' is not a parameter of the study",
                       "name one of the parameters");
  }
  std::vector<double> lower(n), upper(n), x(n), step(n);
  for (std::size_t k = 0; k < n; ++k) {
    const StudyParameter& p = study.parameters[k];
    lower[k] = p.lower_m;
    upper[k] = p.upper_m;
    x[k] = std::clamp(p.base_m, p.lower_m, p.upper_m);
    step[k] = 0.25 * (p.upper_m - p.lower_m);
  }
  const bool constrained = o.subject_to_passes;
  result.algorithm = constrained ? "COBYLA" : "BOBYQA";
  // BOBYQA needs two or more variables; with one, COBYLA (also derivative-free) does the same job.
  const nlopt_algorithm alg = constrained || n < 2 ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA;
  if (alg == NLOPT_LN_COBYLA) result.algorithm = "COBYLA";
  nlopt_opt opt = nlopt_create(alg, static_cast<unsigned>(n));
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_initial_step(opt, step.data());
  nlopt_set_xtol_abs1(opt, o.x_tolerance_m);
  nlopt_set_maxeval(opt, o.max_evaluations);
  if (constrained) {
    nlopt_set_min_objective(opt, objective_constrained, &pb);
    nlopt_add_inequality_constraint(opt, constraint_passes, &pb, 1e-9);
  } else {
    nlopt_set_min_objective(opt, objective_free, &pb);
  }
  double f = 0.0;
  const nlopt_result rc = nlopt_optimize(opt, x.data(), &f);
  nlopt_destroy(opt);
  result.found = pb.have_best;
  std::ostringstream m;
  m << "NLopt " << result.algorithm << " stopped with code " << static_cast<int>(rc) << " after "
    << result.history.size() << " evaluations";
  if (!pb.have_best) m << (constrained ? "; no evaluated variant passes" : "; no variant could be evaluated");
  result.message = m.str();
  return result;
}

}  // namespace floodline::engine
