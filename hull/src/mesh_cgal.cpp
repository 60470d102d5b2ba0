// The only translation unit of the hull layer that includes CGAL (its headers cost about a minute of
// compile time each): reading mesh files and validating hull meshes with Polygon Mesh Processing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "floodline/base/error.hpp"
#include "floodline/hull/mesh.hpp"

namespace floodline::hull {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

std::string fmt_point(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p[0] << ", " << p[1] << ", " << p[2] << ")";
  return s.str();
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

TriangleMesh read_mesh_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError(path, "mesh file does not exist", "check the path (relative to the ship file)");
  if (!std::ifstream(path).good())
    throw InputError(path, "mesh file cannot be read", "check its permissions");
  const std::string ext = lower_extension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".off" && ext != ".ply")
    throw InputError(path, "unknown mesh format '" + ext + "'", "use STL (ASCII or binary), OBJ, OFF or PLY");
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  // CGAL picks the reader by extension; it wants it in lower case.
  bool ok = false;
  if (ext == ".stl") {
    std::ifstream in(path, std::ios::binary);
    ok = CGAL::IO::read_STL(in, points, polygons);
  } else if (ext == ".obj") {
    std::ifstream in(path);
    ok = CGAL::IO::read_OBJ(in, points, polygons);
  } else if (ext == ".off") {
    std::ifstream in(path);
    ok = CGAL::IO::read_OFF(in, points, polygons);
  } else {
    std::ifstream in(path, std::ios::binary);
    ok = CGAL::IO::read_PLY(in, points, polygons);
  }
  if (!ok || polygons.empty())
    throw InputError(path, "could not read a polygon mesh from the file (malformed " + ext.substr(1) + ")",
                     "export the hull again as a closed triangle mesh");
  TriangleMesh mesh;
  mesh.vertices.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point& p = points[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      throw InputError(path, "vertex " + std::to_string(i + 1) + " has a non-finite coordinate",
                       "replace NaN or infinite coordinates");
    mesh.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& poly = polygons[f];
    if (poly.size() < 3)
      throw InputError(path, "face " + std::to_string(f + 1) + " has fewer than three vertices", "");
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      mesh.triangles.push_back({static_cast<std::int32_t>(poly[0]), static_cast<std::int32_t>(poly[k]),
                                static_cast<std::int32_t>(poly[k + 1])});
  }
  return mesh;
}

MeshCheck check_and_orient_mesh(TriangleMesh& mesh) {
  MeshCheck check;
  if (mesh.triangles.empty()) {
    check.errors.push_back("the mesh has no triangles");
    return check;
  }
  std::vector<Point> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    if (!v.allFinite()) {
      check.errors.push_back("a vertex has a non-finite coordinate " + fmt_point(v));
      return check;
    }
    points.emplace_back(v[0], v[1], v[2]);
  }
  // Degenerate triangles: repeated or collinear corners (exact predicate).
  std::vector<std::vector<std::size_t>> polygons;
  polygons.reserve(mesh.triangles.size());
  std::size_t degenerate = 0, first_degenerate = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= points.size()) {
        check.errors.push_back("triangle " + std::to_string(f + 1) +
                               " refers to a vertex that does not exist");
        return check;
      }
    const auto a = static_cast<std::size_t>(t[0]), b = static_cast<std::size_t>(t[1]),
               c = static_cast<std::size_t>(t[2]);
    if (a == b || b == c || a == c || CGAL::collinear(points[a], points[b], points[c])) {
      if (degenerate++ == 0) first_degenerate = f;
    }
    polygons.push_back({a, b, c});
  }
  if (degenerate > 0) {
    const auto& t = mesh.triangles[first_degenerate];
    check.errors.push_back(std::to_string(degenerate) +
                           " degenerate triangle(s) (zero area), the first is triangle " +
                           std::to_string(first_degenerate + 1) + " at " +
                           fmt_point(mesh.vertices[static_cast<std::size_t>(t[0])]));
    return check;
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    check.errors.push_back(
        "the triangles do not form a consistently oriented manifold surface (an edge is shared by more than "
        "two "
        "triangles, or two neighbours traverse their shared edge in the same direction)");
    return check;
  }
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  if (!CGAL::is_closed(sm)) {
    std::size_t border = 0;
    Eigen::Vector3d where = Eigen::Vector3d::Zero();
    for (auto h : sm.halfedges())
      if (sm.is_border(h)) {
        if (border++ == 0) {
          const Point& p = sm.point(sm.source(h));
          where = {p.x(), p.y(), p.z()};
        }
      }
    check.errors.push_back("the mesh is open: " + std::to_string(border) + " border edge(s), the first at " +
                           fmt_point(where));
    return check;
  }
  if (PMP::does_self_intersect(sm)) {
    std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
    PMP::self_intersections(sm, std::back_inserter(pairs));
    std::string msg = "the mesh intersects itself: " + std::to_string(pairs.size()) + " pair(s) of triangles";
    if (!pairs.empty())
      msg += ", the first triangles " + std::to_string(static_cast<std::size_t>(pairs[0].first) + 1) +
             " and " + std::to_string(static_cast<std::size_t>(pairs[0].second) + 1);
    check.errors.push_back(msg);
    return check;
  }
  if (!PMP::is_outward_oriented(sm)) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    check.warnings.push_back("the mesh's normals pointed inwards; it was re-oriented outwards");
  }
  return check;
}

void validate_hull_mesh(TriangleMesh& mesh, const std::string& source, std::vector<std::string>* warnings) {
  MeshCheck c = check_and_orient_mesh(mesh);
  if (!c.ok())
    throw MeshError(
        source, c.errors.front(),
        "a hull must be a closed, consistently oriented triangle mesh without self-intersections");
  if (warnings)
    for (auto& w : c.warnings) warnings->push_back(source + ": " + w);
}

}  // namespace floodline::hull
