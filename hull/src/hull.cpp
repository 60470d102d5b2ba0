#include "floodline/hull/hull.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <tuple>
#include <utility>

#include "floodline/base/error.hpp"
#include "floodline/base/parallel.hpp"
#include "moments.hpp"

namespace floodline::hull {
namespace {

// Leaf size of the moment tree: small leaves mean fewer triangles clipped one by one near the waterline,
// more nodes visited; 8 measured fastest on the 20 000-triangle Wigley benchmark.
constexpr std::int32_t kLeafSize = 8;
// Waterplanes are never far from horizontal in x (trim is small) but turn freely about x (heel): a box
// that is short in y and z is cut by fewer of them, so the tree splits x only when it is at least five times
// the longest of y and z (measured best on the 20 000-triangle Wigley benchmark).
const Eigen::Vector3d kSplitWeight(0.2, 1.0, 1.0);

// A face of at least this many triangles is integrated as a polygon (its boundary edges go into the tree):
// a waterline crosses a convex face's boundary twice, at two edge records each, where it would cross up to
// all of a fan's triangles. A single triangle or a rectangle's two stay triangles (no fewer records cut).
constexpr std::size_t kMinFaceTriangles = 3;

// The tree is built over elements (triangles and flat faces' edges) from their boxes and centres.
struct TreeBuilder {
  const std::vector<Eigen::Vector3d>& lo;  // each element's box
  const std::vector<Eigen::Vector3d>& hi;
  const std::vector<Eigen::Vector3d>& centroid;
  std::vector<std::int32_t> order;
  std::vector<detail::MomentNode>& nodes;

  std::int32_t build(std::int32_t first, std::int32_t count) {
    const auto index = static_cast<std::int32_t>(nodes.size());
    nodes.emplace_back();
    detail::MomentNode node{};
    Eigen::Vector3d box_min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d box_max = -box_min;
    Eigen::Vector3d cmin = box_min, cmax = box_max;
    for (std::int32_t t = first; t < first + count; ++t) {
      const auto e = static_cast<std::size_t>(order[static_cast<std::size_t>(t)]);
      box_min = box_min.cwiseMin(lo[e]);
      box_max = box_max.cwiseMax(hi[e]);
      cmin = cmin.cwiseMin(centroid[e]);
      cmax = cmax.cwiseMax(centroid[e]);
    }
    for (int k = 0; k < 3; ++k) {
      node.centre[k] = 0.5 * (box_min[k] + box_max[k]);
      node.half[k] = 0.5 * (box_max[k] - box_min[k]);
    }
    if (count <= kLeafSize) {
      node.first = first;
      node.count = count;
      node.right = -1;
      nodes[static_cast<std::size_t>(index)] = node;
      return index;
    }
    int axis = 0;
    ((cmax - cmin).cwiseProduct(kSplitWeight)).maxCoeff(&axis);
    const std::int32_t half = count / 2;
    auto begin = order.begin() + first;
    // Ties broken by element index, so the tree (and every sum over it) is the same on every platform.
    std::nth_element(begin, begin + half, begin + count, [&](std::int32_t a, std::int32_t b) {
      const double ca = centroid[static_cast<std::size_t>(a)][axis];
      const double cb = centroid[static_cast<std::size_t>(b)][axis];
      return ca < cb || (ca == cb && a < b);
    });
    node.count = -1;
    nodes[static_cast<std::size_t>(index)] = node;
    const std::int32_t left = build(first, half);
    const std::int32_t right = build(first + half, count - half);
    nodes[static_cast<std::size_t>(index)].first = left;
    nodes[static_cast<std::size_t>(index)].right = right;
    return index;
  }
};

// Quadratic corner sums q_ab = Σ_v v_a v_b + s_a s_b (xx, yy, zz, xy, xz, yz) of the triangle (p0, p1, p2).
void corner_sums(const double* p0, const double* p1, const double* p2, double s[3], double q[6]) {
  constexpr int pa[6] = {0, 1, 2, 0, 0, 1};
  constexpr int pb[6] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < 3; ++k) s[k] = p0[k] + p1[k] + p2[k];
  for (int k = 0; k < 6; ++k)
    q[k] = p0[pa[k]] * p0[pb[k]] + p1[pa[k]] * p1[pb[k]] + p2[pa[k]] * p2[pb[k]] + s[pa[k]] * s[pb[k]];
}

// The flat faces of a mesh: triangles whose three vertices share one coordinate exactly (the planes a
// carving cuts: bulkheads, decks, tank tops), grouped by plane and normal direction and then into pieces
// connected through shared edges. Returns, per triangle, whether it went into a face, and appends the faces'
// boundary edges (as FaceEdge, coordinates relative to `origin`).
std::vector<bool> find_flat_faces(const TriangleMesh& mesh, const Eigen::Vector3d& origin,
                                  std::vector<detail::FaceEdge>& edges) {
  const std::size_t nt = mesh.triangles.size();
  std::vector<bool> in_face(nt, false);
  struct Flat {
    int axis, sign;
    double coordinate;
    std::int32_t triangle;
  };
  std::vector<Flat> flat;
  for (std::size_t t = 0; t < nt; ++t) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][0])];
    const Eigen::Vector3d& b = mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][1])];
    const Eigen::Vector3d& c = mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][2])];
    const Eigen::Vector3d nv = (b - a).cross(c - a);
    for (int k = 0; k < 3; ++k)
      if (a[k] == b[k] && b[k] == c[k] && nv[k] != 0.0) {
        flat.push_back({k, nv[k] > 0.0 ? 1 : -1, a[k], static_cast<std::int32_t>(t)});
        break;
      }
  }
  std::sort(flat.begin(), flat.end(), [](const Flat& p, const Flat& q) {
    return std::tie(p.axis, p.sign, p.coordinate, p.triangle) <
           std::tie(q.axis, q.sign, q.coordinate, q.triangle);
  });
  // Within one plane and direction: pieces by union-find over shared (undirected) edges.
  std::vector<std::int32_t> parent;
  auto find = [&](std::int32_t i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  };
  struct Edge {
    std::int32_t lo, hi, orientation, member;  // undirected key, +1 if directed lo → hi, member of the plane
    bool operator<(const Edge& e) const { return std::tie(lo, hi, member) < std::tie(e.lo, e.hi, e.member); }
  };
  std::vector<Edge> plane_edges;
  for (std::size_t begin = 0; begin < flat.size();) {
    std::size_t end = begin + 1;
    while (end < flat.size() && flat[end].axis == flat[begin].axis && flat[end].sign == flat[begin].sign &&
           flat[end].coordinate == flat[begin].coordinate)
      ++end;
    const std::size_t count = end - begin;
    if (count < kMinFaceTriangles) {
      begin = end;
      continue;
    }
    parent.resize(count);
    std::iota(parent.begin(), parent.end(), 0);
    plane_edges.clear();
    for (std::size_t m = 0; m < count; ++m) {
      const auto& tri = mesh.triangles[static_cast<std::size_t>(flat[begin + m].triangle)];
      for (int v = 0; v < 3; ++v) {
        const std::int32_t u = tri[v], w = tri[(v + 1) % 3];
        plane_edges.push_back({std::min(u, w), std::max(u, w), u < w ? 1 : -1, static_cast<std::int32_t>(m)});
      }
    }
    std::sort(plane_edges.begin(), plane_edges.end());
    for (std::size_t e = 1; e < plane_edges.size(); ++e)
      if (plane_edges[e].lo == plane_edges[e - 1].lo && plane_edges[e].hi == plane_edges[e - 1].hi)
        parent[static_cast<std::size_t>(find(plane_edges[e].member))] = find(plane_edges[e - 1].member);
    // Each piece (named by its root): its size, apex (lowest vertex number) and radius about the apex.
    std::vector<std::int32_t> piece(count), members(count, 0);
    std::vector<std::int32_t> apex(count, std::numeric_limits<std::int32_t>::max());
    std::vector<double> radius(count, 0.0);
    auto triangle_of = [&](std::size_t m) -> const std::array<std::int32_t, 3>& {
      return mesh.triangles[static_cast<std::size_t>(flat[begin + m].triangle)];
    };
    for (std::size_t m = 0; m < count; ++m) {
      const auto root = static_cast<std::size_t>(find(static_cast<std::int32_t>(m)));
      piece[m] = static_cast<std::int32_t>(root);
      ++members[root];
      for (auto v : triangle_of(m)) apex[root] = std::min(apex[root], v);
    }
    for (std::size_t m = 0; m < count; ++m) {
      const auto root = static_cast<std::size_t>(piece[m]);
      if (static_cast<std::size_t>(members[root]) < kMinFaceTriangles) continue;
      in_face[static_cast<std::size_t>(flat[begin + m].triangle)] = true;
      const Eigen::Vector3d& o = mesh.vertices[static_cast<std::size_t>(apex[root])];
      for (auto v : triangle_of(m))
        radius[root] = std::max(radius[root], (mesh.vertices[static_cast<std::size_t>(v)] - o).norm());
    }
    // The boundary of each piece: its edges sorted by piece and key, a run of one undirected edge sums its
    // directions over the piece's triangles; what does not cancel is boundary (an interior edge is used once
    // each way).
    for (auto& e : plane_edges) e.member = piece[static_cast<std::size_t>(e.member)];
    std::sort(plane_edges.begin(), plane_edges.end(), [](const Edge& p, const Edge& q) {
      return std::tie(p.member, p.lo, p.hi) < std::tie(q.member, q.lo, q.hi);
    });
    const int axis = flat[begin].axis, sign = flat[begin].sign;
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    for (std::size_t e = 0; e < plane_edges.size();) {
      std::size_t f = e;
      int net = 0;
      for (; f < plane_edges.size() && plane_edges[f].member == plane_edges[e].member &&
             plane_edges[f].lo == plane_edges[e].lo && plane_edges[f].hi == plane_edges[e].hi;
           ++f)
        net += plane_edges[f].orientation;
      const auto root = static_cast<std::size_t>(plane_edges[e].member);
      if (static_cast<std::size_t>(members[root]) >= kMinFaceTriangles) {
        const Eigen::Vector3d o = mesh.vertices[static_cast<std::size_t>(apex[root])] - origin;
        for (int r = 0; r < std::abs(net); ++r) {
          const std::int32_t from = net > 0 ? plane_edges[e].lo : plane_edges[e].hi;
          const std::int32_t to = net > 0 ? plane_edges[e].hi : plane_edges[e].lo;
          const Eigen::Vector3d a = mesh.vertices[static_cast<std::size_t>(from)] - origin;
          const Eigen::Vector3d b = mesh.vertices[static_cast<std::size_t>(to)] - origin;
          detail::FaceEdge fe{};
          for (int k = 0; k < 3; ++k) {
            fe.o[k] = o[k];
            fe.a[k] = a[k];
            fe.b[k] = b[k];
          }
          fe.area = 0.5 * sign * ((a[i] - o[i]) * (b[j] - o[j]) - (a[j] - o[j]) * (b[i] - o[i]));
          corner_sums(fe.o, fe.a, fe.b, fe.s, fe.q);
          fe.radius = radius[root];
          fe.axis = axis;
          fe.sign = sign;
          edges.push_back(fe);
        }
      }
      e = f;
    }
    begin = end;
  }
  return in_face;
}

// Hull::deck_edge (hull.hpp): per strip of the length and per side, the deck vertex with the largest z + |y|.
std::vector<Eigen::Vector3d> deck_edge_points(const TriangleMesh& mesh, const HullParticulars& hp) {
  constexpr int kStrips = 200;
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (const auto& v : mesh.vertices) {
    x_min = std::min(x_min, v.x());
    x_max = std::max(x_max, v.x());
  }
  // From the aft end (a stern overhang's deck is the first to go under by the stern) to the FP.
  const double x0 = x_min, x1 = hp.length_is_lpp ? std::min(hp.length_m, x_max) : x_max;
  if (!(x1 > x0)) return {};
  std::vector<bool> on_deck(mesh.vertices.size(), false);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d n = (mesh.vertices[static_cast<std::size_t>(t[1])] - a)
                                  .cross(mesh.vertices[static_cast<std::size_t>(t[2])] - a);
    const double len = n.norm();
    if (len > 0.0 && n.z() >= 0.5 * len)
      for (int v = 0; v < 3; ++v) on_deck[static_cast<std::size_t>(t[v])] = true;
  }
  // best[2 k + side]: the vertex index (−1: none) and its score.
  std::vector<std::pair<std::int64_t, double>> best(2 * kStrips, {-1, 0.0});
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!on_deck[i]) continue;
    const Eigen::Vector3d& v = mesh.vertices[i];
    if (v.x() < x0 || v.x() > x1) continue;
    const int strip = std::min(kStrips - 1, static_cast<int>((v.x() - x0) / (x1 - x0) * kStrips));
    const double score = v.z() + std::abs(v.y());
    for (int side = 0; side < 2; ++side) {
      if (side == 0 ? v.y() < 0.0 : v.y() > 0.0) continue;
      auto& b = best[static_cast<std::size_t>(2 * strip + side)];
      if (b.first < 0 || score > b.second) b = {static_cast<std::int64_t>(i), score};
    }
  }
  std::vector<Eigen::Vector3d> points;
  for (const auto& b : best)
    if (b.first >= 0) points.push_back(mesh.vertices[static_cast<std::size_t>(b.first)]);
  return points;
}

}  // namespace

Hull::Hull(TriangleMesh mesh, HullParticulars particulars, FlatFaces flat_faces)
    : mesh_(std::move(mesh)), particulars_(particulars) {
  assert(!mesh_.triangles.empty());
  box_min_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  box_max_ = -box_min_;
  for (const auto& v : mesh_.vertices) {
    box_min_ = box_min_.cwiseMin(v);
    box_max_ = box_max_.cwiseMax(v);
  }
  // Integrals are taken about the box centre: keeps moments small, so results do not depend on where the
  // mesh sits in space beyond round-off.
  origin_ = 0.5 * (box_min_ + box_max_);
  total_volume_m3_ = enclosed_volume_m3(mesh_);
  assert(total_volume_m3_ > 0.0);

  // The tree's elements: the triangles that are not on a flat face, then the flat faces' boundary edges.
  std::vector<detail::FaceEdge> raw_edges;
  const std::vector<bool> in_face = flat_faces == FlatFaces::as_polygons
                                        ? find_flat_faces(mesh_, origin_, raw_edges)
                                        : std::vector<bool>(mesh_.triangles.size(), false);
  // The triangles' records (176 bytes each) are made once, in tree order, after the tree is built: the
  // tree needs only their boxes and centroids.
  std::vector<std::int32_t> triangle_of;  // element -> mesh triangle
  triangle_of.reserve(mesh_.triangles.size());
  for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
    if (!in_face[t]) triangle_of.push_back(static_cast<std::int32_t>(t));
  auto corner = [&](std::size_t t, int v) -> Eigen::Vector3d {
    return mesh_.vertices[static_cast<std::size_t>(mesh_.triangles[t][v])] - origin_;
  };
  const std::size_t nt = triangle_of.size(), ne = raw_edges.size();
  std::vector<Eigen::Vector3d> lo(nt + ne), hi(nt + ne), centroid(nt + ne);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto m = static_cast<std::size_t>(triangle_of[t]);
    const Eigen::Vector3d p0 = corner(m, 0), p1 = corner(m, 1), p2 = corner(m, 2);
    lo[t] = p0.cwiseMin(p1).cwiseMin(p2);
    hi[t] = p0.cwiseMax(p1).cwiseMax(p2);
    centroid[t] = (p0 + p1 + p2) / 3.0;
  }
  for (std::size_t e = 0; e < ne; ++e) {  // an edge's box is its segment's: the apex is not tested
    const Eigen::Vector3d a(raw_edges[e].a), b(raw_edges[e].b);
    lo[nt + e] = a.cwiseMin(b);
    hi[nt + e] = a.cwiseMax(b);
    centroid[nt + e] = 0.5 * (a + b);
  }
  std::vector<std::int32_t> order(nt + ne);
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * (nt + ne) / kLeafSize + 2);
  TreeBuilder builder{lo, hi, centroid, std::move(order), nodes_};
  builder.build(0, static_cast<std::int32_t>(nt + ne));
  // Leaves in tree order (preorder visits their element ranges in increasing order): each leaf's triangles
  // go to corners_, its edges to edges_, both in tree order.
  corners_.reserve(nt);
  edges_.reserve(ne);
  for (auto& node : nodes_) {
    if (node.count < 0) continue;
    const std::int32_t first_triangle = static_cast<std::int32_t>(corners_.size());
    const std::int32_t first_edge = static_cast<std::int32_t>(edges_.size());
    for (std::int32_t i = node.first; i < node.first + node.count; ++i) {
      const auto e = static_cast<std::size_t>(builder.order[static_cast<std::size_t>(i)]);
      if (e < nt) {
        const auto t = static_cast<std::size_t>(triangle_of[e]);
        detail::TriangleCorners c{};
        for (int v = 0; v < 3; ++v) {
          const Eigen::Vector3d p = corner(t, v);
          for (int k = 0; k < 3; ++k) c.v[v][k] = p[k];
        }
        detail::SurfaceMoments one;
        detail::clear(one);
        detail::accumulate_triangle(one, c.v[0], c.v[1], c.v[2]);
        for (int k = 0; k < 3; ++k) c.nv[k] = one.a0[k];
        c.area = one.area;
        corner_sums(c.v[0], c.v[1], c.v[2], c.s, c.q);
        corners_.push_back(c);
      } else
        edges_.push_back(raw_edges[e - nt]);
    }
    node.first = first_triangle;
    node.count = static_cast<std::int32_t>(corners_.size()) - first_triangle;
    node.right = first_edge;
    node.edge_count = static_cast<std::int32_t>(edges_.size()) - first_edge;
  }

  // Node moments, children before parents (children always have larger indices).
  node_moments_.resize(nodes_.size());
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    const detail::MomentNode& n = nodes_[i];
    detail::SurfaceMoments& m = node_moments_[i];
    detail::clear(m);
    if (n.count >= 0) {
      for (std::int32_t t = n.first; t < n.first + n.count; ++t) {
        const auto& c = corners_[static_cast<std::size_t>(t)];
        detail::accumulate_triangle(m, c.v[0], c.v[1], c.v[2]);
      }
      for (std::int32_t e = n.right; e < n.right + n.edge_count; ++e)
        detail::accumulate_face_edge(m, edges_[static_cast<std::size_t>(e)]);
    } else {
      detail::add(m, node_moments_[static_cast<std::size_t>(n.first)]);
      detail::add(m, node_moments_[static_cast<std::size_t>(n.right)]);
    }
  }

  // Section at x_reference for the immersed midship area: each triangle that the plane crosses gives one
  // segment. A vertex on the plane counts as "ahead" (x >= x_ref), so a station exactly there is handled
  // consistently by the two triangles that share each edge.
  const double xr = particulars_.x_reference_m;
  for (const auto& t : mesh_.triangles) {
    const Eigen::Vector3d* p[3];
    bool ahead[3];
    for (int v = 0; v < 3; ++v) {
      p[v] = &mesh_.vertices[static_cast<std::size_t>(t[v])];
      ahead[v] = (*p[v])[0] >= xr;
    }
    if (ahead[0] == ahead[1] && ahead[1] == ahead[2]) continue;
    Eigen::Vector3d cut[2];
    int n = 0;
    for (int v = 0; v < 3; ++v) {
      const int w = (v + 1) % 3;
      if (ahead[v] != ahead[w]) {
        const double s = (xr - (*p[v])[0]) / ((*p[w])[0] - (*p[v])[0]);
        cut[n++] = *p[v] + s * (*p[w] - *p[v]);
      }
    }
    const Eigen::Vector3d normal = (*p[1] - *p[0]).cross(*p[2] - *p[0]);
    const double inplane = std::hypot(normal[1], normal[2]);
    if (n != 2 || inplane == 0.0) continue;
    const double length = std::hypot(cut[1][1] - cut[0][1], cut[1][2] - cut[0][2]);
    section_.push_back({cut[0][1], cut[0][2], cut[1][1], cut[1][2], normal[1] / inplane * length,
                        normal[2] / inplane * length});
  }

  deck_edge_ = deck_edge_points(mesh_, particulars_);
}

HullParticulars particulars_from_extent(const TriangleMesh& mesh) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  HullParticulars p;
  p.length_m = hi[0] - lo[0];
  p.breadth_m = hi[1] - lo[1];
  p.depth_m = hi[2] - lo[2];
  p.x_reference_m = lo[0] + 0.5 * p.length_m;
  p.length_is_lpp = false;
  return p;
}

namespace {
constexpr double kMaxCoordinate_m = 1e6;  // |x|, |y|, |z| of any hull vertex
}  // namespace

Hull make_hull(TriangleMesh mesh, const HullParticulars& particulars, const std::string& source,
               std::vector<std::string>* warnings) {
  if (!(particulars.length_m > 0) || !(particulars.breadth_m > 0) || !(particulars.depth_m > 0))
    throw InputError(source, "length, breadth and depth must be positive", "check the hull's dimensions");
  // Validation and building the moment tree are independent and take about as long each (bench_hull
  // BM_ValidateMesh28k, BM_BuildHull28k): they run side by side. The tree is only built from a mesh whose
  // vertex numbers all exist and that encloses a volume, oriented the way validation will leave it (it
  // flips exactly when the enclosed volume is negative); if validation fails, the tree is thrown away.
  bool indices_ok = !mesh.triangles.empty();
  for (const auto& t : mesh.triangles)
    for (auto v : t) indices_ok = indices_ok && v >= 0 && static_cast<std::size_t>(v) < mesh.vertices.size();
  for (const auto& v : mesh.vertices) indices_ok = indices_ok && v.allFinite();
  // A vertex a thousand kilometres out is no ship (a mesh in millimetres of a 1 km hull still fits), and its
  // products overflow: a volume of 1e180³ is inf − inf = NaN, which validation's exact predicates do not see
  // (found by the PLY fuzzer with assertions on; tests/data/fuzz/ply/).
  double farthest = 0.0;
  for (const auto& v : mesh.vertices)
    if (v.allFinite()) farthest = std::max(farthest, v.cwiseAbs().maxCoeff());
  if (farthest > kMaxCoordinate_m)
    throw MeshError(
        source, "a vertex lies " + short_number(farthest) + " m from the origin",
        "no hull is that large: check the file and its units (metres; millimetres fit up to a 1 km "
        "hull)");
  const double volume = indices_ok ? enclosed_volume_m3(mesh) : 0.0;
  if (!(std::abs(volume) > 0.0)) {
    validate_hull_mesh(mesh, source, warnings);
    // Validation passed, so the mesh is closed and free of self-intersections: a volume that is still not
    // positive is one the floating-point sum cannot resolve (coordinates of wildly different magnitudes).
    if (!(enclosed_volume_m3(mesh) > 0.0))
      throw MeshError(source, "the mesh encloses no volume that floating point can resolve",
                      "check the vertex coordinates (metres expected)");
    return Hull(std::move(mesh), particulars);
  }
  TriangleMesh oriented = mesh;
  if (volume < 0.0)
    for (auto& t : oriented.triangles) std::swap(t[1], t[2]);
  std::optional<Hull> hull;
  parallel_for(2, 2, [&](std::size_t task) {
    if (task == 0)
      validate_hull_mesh(mesh, source, warnings);
    else
      hull.emplace(std::move(oriented), particulars);
  });
  return std::move(*hull);
}

}  // namespace floodline::hull
