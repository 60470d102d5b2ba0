#include "floodline/compartments/compartment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>

#include "carve.hpp"
#include "floodline/base/error.hpp"
#include "floodline/base/parallel.hpp"

namespace floodline::compartments {

const char* to_string(SpaceType t) {
  switch (t) {
    case SpaceType::void_space:
      return "void";
    case SpaceType::stores:
      return "stores";
    case SpaceType::accommodation:
      return "accommodation";
    case SpaceType::machinery:
      return "machinery";
    case SpaceType::dry_cargo:
      return "dry_cargo";
    case SpaceType::container:
      return "container";
    case SpaceType::ro_ro:
      return "ro_ro";
    case SpaceType::liquid:
      return "liquid";
    case SpaceType::cargo_liquid:
      return "cargo_liquid";
  }
  return "unknown";
}

SpaceType parse_space_type(const std::string& name, const std::string& where) {
  for (SpaceType t : {SpaceType::void_space, SpaceType::stores, SpaceType::accommodation,
                      SpaceType::machinery, SpaceType::dry_cargo, SpaceType::container, SpaceType::ro_ro,
                      SpaceType::liquid, SpaceType::cargo_liquid})
    if (name == to_string(t)) return t;
  throw InputError(
      where, "unknown space type '" + name + "'",
      "use void, stores, accommodation, machinery, dry_cargo, container, ro_ro, liquid or cargo_liquid");
}

const char* to_string(Side s) {
  switch (s) {
    case Side::port:
      return "port";
    case Side::starboard:
      return "starboard";
    case Side::centre:
      return "centre";
  }
  return "unknown";
}

// SOLAS II-1/7-3.1 (general spaces) and 7-3.2 (cargo spaces, by draught).
Permeability solas_permeability(SpaceType t) {
  switch (t) {
    case SpaceType::stores:
      return {0.60, 0.60, 0.60};
    case SpaceType::accommodation:
      return {0.95, 0.95, 0.95};
    case SpaceType::machinery:
      return {0.85, 0.85, 0.85};
    case SpaceType::void_space:
      return {0.95, 0.95, 0.95};
    case SpaceType::liquid:
      return {0.95, 0.95, 0.95};  // the other reading, μ = 0, is the intact tank
    case SpaceType::dry_cargo:
      return {0.70, 0.80, 0.95};
    case SpaceType::container:
      return {0.70, 0.80, 0.95};
    case SpaceType::ro_ro:
      return {0.90, 0.90, 0.95};
    case SpaceType::cargo_liquid:
      return {0.70, 0.80, 0.95};
  }
  return {};
}

namespace {

hull::TriangleMesh box_mesh(const Box& b) {
  hull::TriangleMesh m = hull::make_box_mesh(b.x_m[1] - b.x_m[0], b.y_m[1] - b.y_m[0], b.z_m[1] - b.z_m[0]);
  const Eigen::Vector3d shift(b.x_m[0], 0.5 * (b.y_m[0] + b.y_m[1]), b.z_m[0]);
  for (auto& v : m.vertices) v += shift;
  return m;
}

bool contains(const Box& outer, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  return outer.x_m[0] <= lo[0] && outer.x_m[1] >= hi[0] && outer.y_m[0] <= lo[1] && outer.y_m[1] >= hi[1] &&
         outer.z_m[0] <= lo[2] && outer.z_m[1] >= hi[2];
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// hull ∩ box as a closed mesh; an empty mesh when they do not meet.
hull::TriangleMesh carve(const hull::Hull& hull, const Box& b) {
  if (contains(b, hull.box_min(), hull.box_max())) return hull.mesh();
  if (b.x_m[0] >= hull.box_max()[0] || b.x_m[1] <= hull.box_min()[0] || b.y_m[0] >= hull.box_max()[1] ||
      b.y_m[1] <= hull.box_min()[1] || b.z_m[0] >= hull.box_max()[2] || b.z_m[1] <= hull.box_min()[2])
    return {};
  hull::TriangleMesh out;
  if (!detail::intersect_closed_meshes(hull.mesh(), box_mesh(b), &out))
    throw InputError("compartment box", "CGAL could not intersect the box with the hull",
                     "check the hull mesh");
  return out;
}

}  // namespace

Compartment carve_compartment(const hull::Hull& hull, const CompartmentDefinition& def) {
  Box r = def.region;
  if (def.mesh) {  // its own closed mesh: its extents stand for the region
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const auto& v : def.mesh->vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    r = {{lo[0], hi[0]}, {lo[1], hi[1]}, {lo[2], hi[2]}};
  }
  for (const auto& range : {r.x_m, r.y_m, r.z_m})
    if (!(range[1] > range[0]) || !std::isfinite(range[0]) || !std::isfinite(range[1]))
      throw InputError(def.where, "compartment '" + def.name + "' has an empty or non-finite box",
                       "give each range as [min, max] with min < max");
  if (def.permeability && !(*def.permeability >= 0.0 && *def.permeability <= 1.0))
    throw InputError(def.where, "permeability of '" + def.name + "' is outside [0, 1]",
                     "give the fraction of the volume that water can fill");
  hull::TriangleMesh mesh;
  std::shared_ptr<hull::TriangleMesh> own;
  if (def.mesh) {
    own = std::make_shared<hull::TriangleMesh>(*def.mesh);
    hull::validate_hull_mesh(*own, def.where,
                             nullptr);  // closed, no self-intersections; re-oriented if inverted
    if (!detail::intersect_closed_meshes(hull.mesh(), *own, &mesh))
      throw InputError(def.where, "CGAL could not intersect compartment '" + def.name + "' with the hull",
                       "check that its mesh is closed and free of self-intersections");
  } else {
    mesh = carve(hull, r);
  }
  const double volume = mesh.triangles.empty() ? 0.0 : hull::enclosed_volume_m3(mesh);
  if (!(volume > 1e-9 * hull.total_volume_m3()))
    throw InputError(
        def.where, "compartment '" + def.name + "' lies outside the hull (its box holds no hull volume)",
        "check its x, y and z ranges against the hull (x from the AP, y to port, z from the baseline)");
  Compartment c{def.name,
                def.type,
                solas_permeability(def.type),
                r,
                {},
                volume,
                hull::Hull(std::move(mesh), hull.particulars()),
                std::move(own)};
  if (def.permeability) c.permeability = {*def.permeability, *def.permeability, *def.permeability};
  c.bounds.x_m = {c.geometry.box_min()[0], c.geometry.box_max()[0]};
  c.bounds.y_m = {c.geometry.box_min()[1], c.geometry.box_max()[1]};
  c.bounds.z_m = {c.geometry.box_min()[2], c.geometry.box_max()[2]};
  return c;
}

double overlap_volume_m3(const hull::Hull& hull, const Box& a, const Box& b) {
  Box i;
  i.x_m = {std::max(a.x_m[0], b.x_m[0]), std::min(a.x_m[1], b.x_m[1])};
  i.y_m = {std::max(a.y_m[0], b.y_m[0]), std::min(a.y_m[1], b.y_m[1])};
  i.z_m = {std::max(a.z_m[0], b.z_m[0]), std::min(a.z_m[1], b.z_m[1])};
  for (const auto& range : {i.x_m, i.y_m, i.z_m})
    if (!(range[1] > range[0])) return 0.0;  // disjoint or sharing a face
  const hull::TriangleMesh m = carve(hull, i);
  return m.triangles.empty() ? 0.0 : hull::enclosed_volume_m3(m);
}

double overlap_volume_m3(const Compartment& a, const Compartment& b) {
  for (int k = 0; k < 3; ++k) {
    const double lo = std::max(a.geometry.box_min()[k], b.geometry.box_min()[k]);
    const double hi = std::min(a.geometry.box_max()[k], b.geometry.box_max()[k]);
    if (!(hi - lo > 1e-9 * (1.0 + std::abs(hi)))) return 0.0;  // disjoint or sharing a face
  }
  hull::TriangleMesh m;
  if (!detail::intersect_closed_meshes(a.geometry.mesh(), b.geometry.mesh(), &m))
    throw InputError("compartments '" + a.name + "' and '" + b.name + "'", "CGAL could not intersect them",
                     "check their geometry");
  return m.triangles.empty() ? 0.0 : std::max(0.0, hull::enclosed_volume_m3(m));
}

std::vector<Compartment> build_compartments(const hull::Hull& hull,
                                            const std::vector<CompartmentDefinition>& defs,
                                            double overlap_tolerance_m3, int threads) {
  for (std::size_t i = 0; i < defs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (defs[i].name == defs[j].name)
        throw InputError(defs[i].where, "compartment '" + defs[i].name + "' is defined twice", "rename one");
  // Each compartment is carved on its own thread's CGAL objects (none is shared: CGAL's rule for threads)
  // into its own slot, so the compartments are the same for any thread count; the first failing one by order
  // is the error reported, as in a loop. On two cores the Ro-Ro's 94 load in 0.50 s instead of 0.70 s.
  std::vector<std::optional<Compartment>> carved(defs.size());
  parallel_for(defs.size(), threads, [&](std::size_t i) { carved[i] = carve_compartment(hull, defs[i]); });
  std::vector<Compartment> out;
  out.reserve(defs.size());
  double total = 0.0;
  for (auto& c : carved) {
    out.push_back(std::move(*c));
    total += out.back().volume_m3;
  }
  for (std::size_t i = 0; i < defs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const double v = defs[i].mesh || defs[j].mesh ? overlap_volume_m3(out[i], out[j])
                                                    : overlap_volume_m3(hull, defs[i].region, defs[j].region);
      if (v > overlap_tolerance_m3)
        throw InputError(
            defs[i].where,
            "compartments '" + defs[j].name + "' and '" + defs[i].name + "' overlap by " + fmt(v) + " m³",
            "make their boxes meet at a face instead of overlapping");
    }
  if (total > hull.total_volume_m3() * (1.0 + 1e-9))
    throw InputError(defs.empty() ? "compartments" : defs.back().where,
                     "the compartments hold " + fmt(total) + " m³, more than the hull's " +
                         fmt(hull.total_volume_m3()) + " m³",
                     "check for overlapping compartments");
  return out;
}

namespace {

// The largest |y| of triangle p on the line {x, z}, if larger than `best`.
void widen_half_breadth(const Eigen::Vector3d* const p[3], double x, double z, double& best) {
  // Segment of the triangle in the plane x = const, then its point at z.
  Eigen::Vector3d seg[3];
  int n = 0;
  for (int k = 0; k < 3 && n < 3; ++k) {
    const Eigen::Vector3d& a = *p[k];
    const Eigen::Vector3d& b = *p[(k + 1) % 3];
    if ((a[0] - x) * (b[0] - x) <= 0.0 && a[0] != b[0]) {
      const double s = (x - a[0]) / (b[0] - a[0]);
      seg[n++] = a + s * (b - a);
    } else if (a[0] == x && b[0] == x) {
      seg[n++] = a;
      if (n < 3) seg[n++] = b;
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const Eigen::Vector3d& a = seg[i];
      const Eigen::Vector3d& b = seg[j];
      if ((a[2] - z) * (b[2] - z) > 0.0) continue;
      const double y = a[2] == b[2] ? std::max(std::abs(a[1]), std::abs(b[1]))
                                    : std::abs(a[1] + (z - a[2]) / (b[2] - a[2]) * (b[1] - a[1]));
      best = std::max(best, y);
    }
}

}  // namespace

double half_breadth_m(const hull::Hull& hull, double x, double z) {
  const auto& m = hull.mesh();
  double best = 0.0;
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &m.vertices[static_cast<std::size_t>(t[k])];
    widen_half_breadth(p, x, z, best);
  }
  return best;
}

std::vector<double> half_breadths_m(const hull::Hull& hull, const std::vector<double>& xs_m, double z) {
  std::vector<std::size_t> order(xs_m.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return xs_m[a] < xs_m[b]; });
  std::vector<double> sorted(xs_m.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = xs_m[order[k]];
  std::vector<double> best(xs_m.size(), 0.0);
  const auto& m = hull.mesh();
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &m.vertices[static_cast<std::size_t>(t[k])];
    // An edge meets the plane x = const only within its own x extent, so a triangle reaches only the
    // stations within its own: the others are skipped, and each station's maximum is the one a pass over
    // every triangle would find (a maximum does not depend on the order it is taken in).
    const double lo = std::min({(*p[0])[0], (*p[1])[0], (*p[2])[0]});
    const double hi = std::max({(*p[0])[0], (*p[1])[0], (*p[2])[0]});
    for (auto it = std::lower_bound(sorted.begin(), sorted.end(), lo); it != sorted.end() && *it <= hi; ++it)
      widen_half_breadth(p, *it, z, best[order[static_cast<std::size_t>(it - sorted.begin())]]);
  }
  return best;
}

Placement place(const Compartment& c, const hull::Hull& hull, const std::vector<double>& zones, double ds) {
  Placement p;
  const double ls = zones.back() - zones.front();
  const double tol = 1e-6 * ls;
  const double x0 = c.bounds.x_m[0], x1 = c.bounds.x_m[1];
  if (x0 < zones.front() - tol || x1 > zones.back() + tol)
    throw InputError("compartment '" + c.name + "'",
                     "extends from x = " + fmt(x0) + " to " + fmt(x1) + " m, outside the damage zones [" +
                         fmt(zones.front()) + ", " + fmt(zones.back()) + "] m",
                     "extend subdivision.zones_x_m to cover it, or trim the compartment");
  auto zone_of = [&](double x) {
    for (std::size_t k = 0; k + 1 < zones.size(); ++k)
      if (x < zones[k + 1]) return static_cast<int>(k) + 1;
    return static_cast<int>(zones.size()) - 1;
  };
  p.first_zone = zone_of(x0 + tol);
  p.last_zone = zone_of(x1 - tol);
  const double ytol = 1e-6 * hull.particulars().breadth_m;
  const double y0 = c.bounds.y_m[0], y1 = c.bounds.y_m[1];
  p.side = y0 >= -ytol ? Side::port : y1 <= ytol ? Side::starboard : Side::centre;
  const double half_b = 0.5 * hull.particulars().breadth_m;
  p.z_bottom_m = c.bounds.z_m[0];
  p.z_top_m = c.bounds.z_m[1];
  // SOLAS II-1/7-1.1.2: mean transverse distance at ds from the shell to the inboard boundary.
  const int samples = 21;
  std::vector<double> stations(samples);
  for (int k = 0; k < samples; ++k)
    stations[static_cast<std::size_t>(k)] = x0 + (x1 - x0) * (k + 0.5) / samples;
  double shell = 0.0;
  for (double b : half_breadths_m(hull, stations, ds)) shell += b;
  p.shell_half_breadth_m = shell / samples;
  if (p.side == Side::centre) {
    p.b_m = half_b;
    return p;
  }
  const double inboard = p.side == Side::port ? y0 : -y1;
  p.b_m = std::clamp(p.shell_half_breadth_m - inboard, 0.0, half_b);
  return p;
}

}  // namespace floodline::compartments
