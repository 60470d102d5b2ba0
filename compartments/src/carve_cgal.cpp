// The compartments layer's one CGAL translation unit: hull ∩ box by corefinement (built once per
// compartment).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <vector>

#include "carve.hpp"

namespace floodline::compartments::detail {
namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

SurfaceMesh to_surface_mesh(const hull::TriangleMesh& m) {
  SurfaceMesh sm;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(m.vertices.size());
  for (const auto& p : m.vertices) v.push_back(sm.add_vertex(Kernel::Point_3(p[0], p[1], p[2])));
  for (const auto& t : m.triangles)
    sm.add_face(v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
                v[static_cast<std::size_t>(t[2])]);
  return sm;
}

// CGAL's corefinement returns the same surface with its vertices and faces in an order that depends on
// memory addresses (and so on the environment, the path of the ship file, the allocator): every sum over
// the triangles then differs in its last bits from run to run, and a symmetric damage case near a
// bifurcation can settle on another heel. Sorting vertices by their coordinates and faces by their
// (rotated) vertex indices makes the mesh, and every hydrostatic sum over it, a function of the geometry.
void canonicalize(hull::TriangleMesh* m) {
  const std::size_t nv = m->vertices.size();
  std::vector<std::int32_t> order(nv);
  for (std::size_t i = 0; i < nv; ++i) order[i] = static_cast<std::int32_t>(i);
  auto less = [&](std::int32_t a, std::int32_t b) {
    const auto& p = m->vertices[static_cast<std::size_t>(a)];
    const auto& q = m->vertices[static_cast<std::size_t>(b)];
    if (p[0] != q[0]) return p[0] < q[0];
    if (p[1] != q[1]) return p[1] < q[1];
    return p[2] < q[2];
  };
  std::stable_sort(order.begin(), order.end(), less);
  std::vector<std::int32_t> new_index(nv);
  std::vector<Eigen::Vector3d> vertices(nv);
  for (std::size_t k = 0; k < nv; ++k) {
    new_index[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
    vertices[k] = m->vertices[static_cast<std::size_t>(order[k])];
  }
  for (auto& t : m->triangles) {
    for (auto& i : t) i = new_index[static_cast<std::size_t>(i)];
    // Rotate (keeping the orientation) so the smallest index comes first.
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
  }
  std::sort(m->triangles.begin(), m->triangles.end());
  m->vertices = std::move(vertices);
}
}  // namespace

bool intersect_closed_meshes(const hull::TriangleMesh& a, const hull::TriangleMesh& b,
                             hull::TriangleMesh* out) {
  SurfaceMesh ma = to_surface_mesh(a), mb = to_surface_mesh(b), result;
  if (!PMP::corefine_and_compute_intersection(ma, mb, result)) return false;
  out->vertices.clear();
  out->triangles.clear();
  std::vector<std::int32_t> index(result.number_of_vertices() + result.number_of_removed_vertices(), -1);
  for (auto vi : result.vertices()) {
    const auto& p = result.point(vi);
    index[static_cast<std::size_t>(vi)] = static_cast<std::int32_t>(out->vertices.size());
    out->vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (auto f : result.faces()) {
    std::array<std::int32_t, 3> t{};
    int k = 0;
    for (auto h : CGAL::halfedges_around_face(result.halfedge(f), result)) {
      if (k < 3) t[static_cast<std::size_t>(k)] = index[static_cast<std::size_t>(result.target(h))];
      ++k;
    }
    if (k == 3) out->triangles.push_back(t);
  }
  canonicalize(out);
  return true;
}

}  // namespace floodline::compartments::detail
