// Repairing meshes as design tools export them (ship file `repair: true`, docs/ship-file.md) with CGAL
// Polygon Mesh Processing. A translation unit of its own: CGAL's corefinement and self-intersection removal
// headers cost more than a minute of compile time.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_mesh_to_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

#include "floodline/hull/mesh.hpp"

namespace floodline::hull {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using ExactKernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactMesh = CGAL::Surface_mesh<ExactKernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
using Soup = std::vector<std::vector<std::size_t>>;

std::string at(const Point& p) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

Point centroid(const std::vector<Point>& pts, const std::vector<std::size_t>& poly) {
  double x = 0, y = 0, z = 0;
  for (std::size_t i : poly) {
    x += pts[i].x();
    y += pts[i].y();
    z += pts[i].z();
  }
  const double n = static_cast<double>(poly.size());
  return {x / n, y / n, z / n};
}

// The places of a kind of change: the first few, and the z range of all (so "above the waterline" can be
// read off).
struct Places {
  std::size_t count = 0;
  std::string first;
  double z_min = 0.0, z_max = 0.0;
  void add(const Point& p) {
    if (count == 0) z_min = z_max = p.z();
    z_min = std::min(z_min, p.z());
    z_max = std::max(z_max, p.z());
    if (count < 3) first += (count ? ", " : "") + at(p);
    ++count;
  }
  std::string text() const {
    std::ostringstream s;
    s << "at " << first << (count > 3 ? ", …" : "");
    if (count > 1) s << " (z from " << z_min << " to " << z_max << " m)";
    return s.str();
  }
};

// Vertices closer than `tol` merged (grid hashing over cells of size tol; the lowest index of a cluster
// survives, so the result does not depend on hash order).
std::size_t weld(std::vector<Point>& pts, Soup& polys, double tol, Places& where) {
  if (tol <= 0.0 || pts.empty()) return 0;
  using Cell = std::array<long long, 3>;
  std::map<Cell, std::vector<std::size_t>> grid;
  auto cell = [&](const Point& p) {
    return Cell{static_cast<long long>(std::floor(p.x() / tol)),
                static_cast<long long>(std::floor(p.y() / tol)),
                static_cast<long long>(std::floor(p.z() / tol))};
  };
  std::vector<std::size_t> target(pts.size());
  std::size_t merged = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    target[i] = i;
    const Cell c = cell(pts[i]);
    bool found = false;
    for (long long dx = -1; dx <= 1 && !found; ++dx)
      for (long long dy = -1; dy <= 1 && !found; ++dy)
        for (long long dz = -1; dz <= 1 && !found; ++dz) {
          auto it = grid.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == grid.end()) continue;
          for (std::size_t j : it->second)
            if (CGAL::squared_distance(pts[i], pts[j]) <= tol * tol) {
              target[i] = j;
              found = true;
              break;
            }
        }
    if (found) {
      if (pts[i] != pts[target[i]]) {  // exact duplicates are merged silently by CGAL anyway
        ++merged;
        where.add(pts[i]);
      }
    } else {
      grid[c].push_back(i);
    }
  }
  for (auto& poly : polys)
    for (auto& v : poly) v = target[v];
  return merged;
}

bool degenerate(const std::vector<Point>& pts, const std::vector<std::size_t>& t) {
  return t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || CGAL::collinear(pts[t[0]], pts[t[1]], pts[t[2]]);
}

std::size_t count_self_intersections(const SurfaceMesh& sm, Places* where) {
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  if (where)
    for (const auto& p : pairs) {
      std::vector<Point> corners;
      for (auto v : CGAL::vertices_around_face(sm.halfedge(p.first), sm)) corners.push_back(sm.point(v));
      where->add(Point((corners[0].x() + corners[1].x() + corners[2].x()) / 3,
                       (corners[0].y() + corners[1].y() + corners[2].y()) / 3,
                       (corners[0].z() + corners[1].z() + corners[2].z()) / 3));
    }
  return pairs.size();
}

std::string plural(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Closed parts of a mesh that overlap (two halves of a hull, a deck exported as a closed slab over the hull)
// enclose their union; a Boolean union in exact arithmetic joins them and removes the doubly covered
// faces. Parts that are not closed are left as they are.
std::size_t unite_components(SurfaceMesh& sm, Places& where) {
  std::vector<SurfaceMesh> parts;
  PMP::split_connected_components(sm, parts);
  if (parts.size() < 2) return 0;
  for (const auto& p : parts)
    if (!CGAL::is_closed(p)) return 0;
  std::vector<ExactMesh> exact(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) {
    CGAL::copy_face_graph(parts[i], exact[i]);
    if (!PMP::is_outward_oriented(exact[i])) PMP::reverse_face_orientations(exact[i]);
  }
  ExactMesh united = exact[0];
  std::size_t joined = 0;
  for (std::size_t i = 1; i < exact.size(); ++i) {
    if (PMP::does_self_intersect(exact[i])) return 0;
    ExactMesh out;
    if (!PMP::corefine_and_compute_union(united, exact[i], out)) return 0;
    united = std::move(out);
    const auto box = CGAL::Polygon_mesh_processing::bbox(parts[i]);
    where.add(Point(0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()),
                    0.5 * (box.zmin() + box.zmax())));
    ++joined;
  }
  SurfaceMesh result;
  CGAL::copy_face_graph(united, result);
  PMP::triangulate_faces(result);
  sm = std::move(result);
  return joined;
}

}  // namespace

MeshRepair repair_mesh(TriangleMesh& mesh, double weld_tolerance_m) {
  MeshRepair r;
  r.volume_before_m3 = std::abs(enclosed_volume_m3(mesh));
  std::vector<Point> pts;
  pts.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) pts.emplace_back(v[0], v[1], v[2]);
  Soup polys;
  polys.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    polys.push_back(
        {static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});

  // 1. Small gaps: vertices within the tolerance become one.
  Places welded;
  r.vertices_welded = weld(pts, polys, weld_tolerance_m, welded);
  if (r.vertices_welded)
    r.changes.push_back(plural(r.vertices_welded, "vertex", "vertices") +
                        " welded to a neighbour closer than " +
                        [&] {
                          std::ostringstream s;
                          s << weld_tolerance_m;
                          return s.str();
                        }() +
                        " m " + welded.text());

  // 2. Degenerate triangles (zero area): a flap or a sliver contributes nothing to any integral.
  {
    Places where;
    Soup kept;
    kept.reserve(polys.size());
    for (auto& t : polys) {
      if (degenerate(pts, t)) {
        where.add(centroid(pts, t));
        continue;
      }
      kept.push_back(std::move(t));
    }
    r.degenerate_triangles_removed = polys.size() - kept.size();
    polys.swap(kept);
    if (r.degenerate_triangles_removed)
      r.changes.push_back(
          plural(r.degenerate_triangles_removed, "degenerate triangle", "degenerate triangles") +
          " (zero area) removed " + where.text());
  }

  // 3. Duplicates: a triangle given twice the same way is kept once; two facing opposite ways are an
  //    internal wall (the two halves' centreplane caps) and both go.
  {
    std::map<std::array<std::size_t, 3>, std::vector<std::size_t>> by_corners;
    for (std::size_t f = 0; f < polys.size(); ++f) {
      std::array<std::size_t, 3> key{polys[f][0], polys[f][1], polys[f][2]};
      std::sort(key.begin(), key.end());
      by_corners[key].push_back(f);
    }
    std::vector<bool> drop(polys.size(), false);
    Places where;
    auto same_way = [&](std::size_t a, std::size_t b) {
      // Cyclic rotations of each other.
      for (int k = 0; k < 3; ++k)
        if (polys[a][0] == polys[b][k] && polys[a][1] == polys[b][(k + 1) % 3]) return true;
      return false;
    };
    for (const auto& [key, faces] : by_corners) {
      if (faces.size() < 2) continue;
      std::vector<std::size_t> forward{faces[0]}, backward;
      for (std::size_t i = 1; i < faces.size(); ++i)
        (same_way(faces[0], faces[i]) ? forward : backward).push_back(faces[i]);
      // Opposite pairs cancel; of what is left, one copy stays.
      const std::size_t pairs = std::min(forward.size(), backward.size());
      std::vector<std::size_t> gone(forward.begin(), forward.begin() + static_cast<long>(pairs));
      gone.insert(gone.end(), backward.begin(), backward.begin() + static_cast<long>(pairs));
      const auto& rest = forward.size() > backward.size() ? forward : backward;
      for (std::size_t i = pairs + 1; i < rest.size(); ++i) gone.push_back(rest[i]);
      for (std::size_t f : gone) drop[f] = true;
      if (!gone.empty()) where.add(centroid(pts, polys[faces[0]]));
    }
    Soup kept;
    for (std::size_t f = 0; f < polys.size(); ++f)
      if (!drop[f]) kept.push_back(std::move(polys[f]));
    r.duplicate_triangles_removed = polys.size() - kept.size();
    polys.swap(kept);
    if (r.duplicate_triangles_removed)
      r.changes.push_back(plural(r.duplicate_triangles_removed, "duplicate triangle", "duplicate triangles") +
                          " removed " + where.text());
  }

  // 4. CGAL's soup repair (exactly equal points merged, vertices no triangle uses dropped), then a
  //    consistent orientation; a non-manifold vertex or edge is split so every part is manifold.
  PMP::repair_polygon_soup(pts, polys);
  const std::size_t before_orient = pts.size();
  PMP::orient_polygon_soup(pts, polys);
  r.vertices_split = pts.size() - before_orient;
  if (r.vertices_split)
    r.changes.push_back(plural(r.vertices_split, "non-manifold vertex", "non-manifold vertices") +
                        " split so that every edge joins at most two triangles");

  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(pts, polys, sm);

  // 5. Borders whose edges coincide are stitched together.
  r.edges_stitched = PMP::stitch_borders(sm);
  if (r.edges_stitched)
    r.changes.push_back(plural(r.edges_stitched, "pair of border edges", "pairs of border edges") +
                        " stitched");

  // 6. Closed parts that overlap are united.
  {
    Places where;
    r.components_united = unite_components(sm, where);
    if (r.components_united)
      r.changes.push_back(
          plural(r.components_united + 1, "overlapping closed part", "overlapping closed parts") +
          " united (Boolean union), the centres of the parts joined to the first " + where.text());
  }

  // 7. Self-intersections left inside one part: cut out and refilled locally.
  {
    Places where;
    r.self_intersections_before = count_self_intersections(sm, &where);
    if (r.self_intersections_before) {
      PMP::experimental::remove_self_intersections(sm, CGAL::parameters::preserve_genus(false));
      sm.collect_garbage();
      r.self_intersections_after = count_self_intersections(sm, nullptr);
      r.changes.push_back(plural(r.self_intersections_before, "self-intersecting pair of triangles",
                                 "self-intersecting pairs of triangles") +
                          " " + where.text() + ": the faces involved cut out and the holes refilled" +
                          (r.self_intersections_after
                               ? " (" + std::to_string(r.self_intersections_after) + " pair(s) remain)"
                               : ""));
    }
  }

  // Back to the plain mesh.
  TriangleMesh out;
  std::vector<Point> out_pts;
  Soup out_polys;
  PMP::polygon_mesh_to_polygon_soup(sm, out_pts, out_polys);
  out.vertices.reserve(out_pts.size());
  for (const auto& p : out_pts) out.vertices.emplace_back(p.x(), p.y(), p.z());
  for (const auto& poly : out_polys)
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      out.triangles.push_back({static_cast<std::int32_t>(poly[0]), static_cast<std::int32_t>(poly[k]),
                               static_cast<std::int32_t>(poly[k + 1])});
  mesh = std::move(out);
  r.volume_after_m3 = std::abs(enclosed_volume_m3(mesh));
  return r;
}

}  // namespace floodline::hull
