// The only translation unit of the hull layer that includes CGAL (its headers cost about a minute of
// compile time each): reading mesh files and validating hull meshes with Polygon Mesh Processing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/STL.h>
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
#include <tuple>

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

void write_mesh_file(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".stl" && ext != ".obj" && ext != ".off" && ext != ".ply")
    throw InputError(path, "unknown mesh format '" + ext + "'", "write .stl, .obj, .off or .ply");
  std::vector<Point> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.emplace_back(v[0], v[1], v[2]);
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    polygons.push_back(
        {static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2])});
  bool ok = false;
  if (ext == ".stl") {
    std::ofstream out(path, std::ios::binary);
    ok = out && CGAL::IO::write_STL(out, points, polygons, CGAL::parameters::use_binary_mode(true));
  } else {
    ok = CGAL::IO::write_polygon_soup(path, points, polygons, CGAL::parameters::stream_precision(17));
  }
  if (!ok) throw InputError(path, "could not write the mesh", "check that the folder exists and is writable");
}

namespace {

// The first few defects of one kind, with where they are; the message counts all of them.
struct Defects {
  std::size_t count = 0;
  std::string first;
  void add(const std::string& item) {
    if (count < 5) first += (count ? "; " : "") + item;
    ++count;
  }
  std::string text(const std::string& kind) const {
    return std::to_string(count) + " " + kind + ": " + first + (count > 5 ? "; …" : "");
  }
};

std::string tri(std::size_t f) {
  return "triangle " + std::to_string(f + 1);
}

Eigen::Vector3d tri_centroid(const TriangleMesh& m, std::size_t f) {
  const auto& t = m.triangles[f];
  return (m.vertices[static_cast<std::size_t>(t[0])] + m.vertices[static_cast<std::size_t>(t[1])] +
          m.vertices[static_cast<std::size_t>(t[2])]) /
         3.0;
}

constexpr const char* kNumbering =
    " (triangle numbers are 1-based, in the order of the file; coordinates in ship axes, m)";

}  // namespace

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
  Defects degenerate;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || static_cast<std::size_t>(t[k]) >= points.size()) {
        check.errors.push_back(tri(f) + " refers to a vertex that does not exist" + kNumbering);
        return check;
      }
    const auto a = static_cast<std::size_t>(t[0]), b = static_cast<std::size_t>(t[1]),
               c = static_cast<std::size_t>(t[2]);
    if (a == b || b == c || a == c || CGAL::collinear(points[a], points[b], points[c]))
      degenerate.add(tri(f) + " at " + fmt_point(tri_centroid(mesh, f)));
    polygons.push_back({a, b, c});
  }
  if (degenerate.count > 0) {
    check.errors.push_back(degenerate.text("degenerate triangle(s) (zero area)") + kNumbering);
    return check;
  }
  // Edges: each must join exactly two triangles that traverse it in opposite directions. One sort of the
  // (undirected) edges finds every open, over-shared and inconsistently oriented edge with its place.
  struct Edge {
    std::int32_t lo, hi;
    std::uint32_t face;
    bool forward;  // traversed lo → hi
  };
  std::vector<Edge> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k) {
      const std::int32_t a = t[k], b = t[(k + 1) % 3];
      edges.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(f), a < b});
    }
  }
  std::sort(edges.begin(), edges.end(), [](const Edge& p, const Edge& q) {
    return std::tie(p.lo, p.hi, p.face) < std::tie(q.lo, q.hi, q.face);
  });
  Defects open, shared, flipped;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    const Eigen::Vector3d mid = 0.5 * (mesh.vertices[static_cast<std::size_t>(edges[i].lo)] +
                                       mesh.vertices[static_cast<std::size_t>(edges[i].hi)]);
    if (j - i == 1) {
      open.add("edge of " + tri(edges[i].face) + " at " + fmt_point(mid));
    } else if (j - i > 2) {
      std::string faces;
      for (std::size_t k = i; k < j && k < i + 4; ++k)
        faces += (k > i ? ", " : "") + std::to_string(edges[k].face + 1);
      shared.add("edge at " + fmt_point(mid) + " shared by " + std::to_string(j - i) + " triangles (" +
                 faces + (j - i > 4 ? ", …" : "") + ")");
    } else if (edges[i].forward == edges[i + 1].forward) {
      flipped.add("triangles " + std::to_string(edges[i].face + 1) + " and " +
                  std::to_string(edges[i + 1].face + 1) + " at " + fmt_point(mid));
    }
    i = j;
  }
  if (shared.count > 0) {
    check.errors.push_back(
        "the mesh is not manifold: " + shared.text("edge(s) shared by more than two triangles") + kNumbering);
    return check;
  }
  if (flipped.count > 0) {
    check.errors.push_back(
        "the mesh is not consistently oriented: " +
        flipped.text("pair(s) of neighbours traverse their shared edge in the same direction") + kNumbering);
    return check;
  }
  if (open.count > 0) {
    check.errors.push_back("the mesh is open: " + open.text("border edge(s)") + kNumbering);
    return check;
  }
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    check.errors.push_back(
        "the mesh is not manifold: a vertex joins two parts of the surface that share no edge (a pinched "
        "vertex)");
    return check;
  }
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
  PMP::self_intersections(sm, std::back_inserter(pairs));
  if (!pairs.empty()) {
    // polygon_soup_to_polygon_mesh keeps the soup's face order, so face i is triangle i of the file.
    Defects crossing;
    for (const auto& p : pairs) {
      const auto a = static_cast<std::size_t>(p.first), b = static_cast<std::size_t>(p.second);
      crossing.add("triangles " + std::to_string(std::min(a, b) + 1) + " and " +
                   std::to_string(std::max(a, b) + 1) + " at " +
                   fmt_point(tri_centroid(mesh, std::min(a, b))));
    }
    check.errors.push_back("the mesh intersects itself: " + crossing.text("pair(s) of triangles") +
                           kNumbering);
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
    throw MeshError(source, c.errors.front(),
                    "a mesh must be closed, manifold, consistently oriented and free of self-intersections; "
                    "give `repair: true` beside `mesh:` in the ship file to repair it with CGAL (what was "
                    "changed is reported), or repair it in the design tool");
  if (warnings)
    for (auto& w : c.warnings) warnings->push_back(source + ": " + w);
}

}  // namespace floodline::hull
