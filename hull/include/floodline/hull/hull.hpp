#pragma once
// A hull ready for hydrostatics: a validated mesh plus the moment tree that makes every waterplane
// evaluation O(triangles near the waterline) and allocation-free.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "floodline/hull/mesh.hpp"

namespace floodline::hull {

// Principal dimensions used for drafts, trim and form coefficients.
struct HullParticulars {
  double length_m = 0.0;       // Lpp: AP at x = 0, FP at x = length_m
  double breadth_m = 0.0;      // moulded breadth B
  double depth_m = 0.0;        // moulded depth D (deck at side amidships)
  double x_reference_m = 0.0;  // where "draft" is measured (Lpp/2 by convention)
  // true: length_m is the Lpp (given, or defined by the geometry); false: it is only the mesh's x extent,
  // and the form coefficients take Lwl instead.
  bool length_is_lpp = true;
};

namespace detail {
// Surface moments of a piece of the hull surface, in coordinates relative to Hull::origin():
//   a0[j]       = ∫ N_j dA                 (vector area)
//   m1[i][j]    = ∫ p_i N_j dA
//   m2[s][j]    = ∫ p_a p_b N_j dA,  s = symmetric index of (a, b): xx, yy, zz, xy, xz, yz
//   area        = ∫ dA
// N is the outward unit normal. Everything the hydrostatics need at any waterplane is a contraction of
// these with the plane (see hydrostatics.cpp).
struct SurfaceMoments {
  double a0[3];
  double m1[3][3];
  double m2[6][3];
  double area;
};

// A node of the moment tree: its bounding box as centre and half-extent (the plane test is then two dot
// products), kept compact so the traversal stays in cache; the node's moments live in a separate array.
struct MomentNode {
  double centre[3], half[3];
  std::int32_t first, count;  // leaf: triangle range; inner: count = -1, first = index of left child
  std::int32_t right;         // inner: index of the right child; leaf: first of its face edges
  std::int32_t edge_count;    // leaf: number of face edges (from `right`); inner: 0
};

// A triangle of the tree (relative to the origin), stored in tree order for locality, with what the
// kernel would otherwise recompute at every waterplane: vector area, area, corner sum S and the quadratic
// corner sums q_ab = Σ_v v_a v_b + S_a S_b (xx, yy, zz, xy, xz, yz).
struct TriangleCorners {
  double v[3][3];
  double nv[3];
  double area;
  double s[3];
  double q[6];
};

// A boundary edge a → b of a flat face: a connected piece of the surface that lies in one plane p_k = const
// with one outward normal σ e_k (a bulkhead, deck, tank top or flat side, which a carving triangulates into
// fans). The kernel takes such a face's moments from its boundary instead of its triangles: the fan of the
// boundary's directed edges from any point o is the face, with signed areas (Green's theorem), so the wet
// part of the face is the fan of its wet edge parts plus, along the waterline chords, the triangles (o, x0,
// x) to each point x where the boundary crosses the water (added where it enters, subtracted where it leaves;
// x0 any one point of the waterline in the face's plane), and no crossing needs its partner. Each edge stores
// the triangle (o, a, b), o the face's apex (one of its vertices), like TriangleCorners.
struct FaceEdge {
  double o[3], a[3], b[3];  // relative to the origin
  double area;              // signed area of (o, a, b) about σ e_k
  double s[3];              // o + a + b
  double q[6];              // Σ_v v_a v_b + s_a s_b over (o, a, b)
  double radius;            // the face's farthest vertex from o
  std::int32_t axis;        // k
  std::int32_t sign;        // σ
};

// A segment of the hull's section at x = x_reference, for the immersed midship area.
struct SectionSegment {
  double y0, z0, y1, z1;  // endpoints, in ship axes (absolute, like the plane offsets that clip them)
  double ny, nz;          // outward normal times length (in the section plane)
};
}  // namespace detail

// How the Hull treats flat faces: as polygons (the kernel integrates their boundaries; the default), or as
// the triangles of the mesh (for tests that compare the two, which agree to rounding).
enum class FlatFaces { as_polygons, as_triangles };

class Hull {
 public:
  // `mesh` must be closed and outward oriented (validate_hull_mesh); a broken contract is an assertion.
  Hull(TriangleMesh mesh, HullParticulars particulars, FlatFaces flat_faces = FlatFaces::as_polygons);

  const TriangleMesh& mesh() const { return mesh_; }
  const HullParticulars& particulars() const { return particulars_; }
  double total_volume_m3() const { return total_volume_m3_; }
  const Eigen::Vector3d& box_min() const { return box_min_; }
  const Eigen::Vector3d& box_max() const { return box_max_; }

  // Internals for the integration kernels.
  const Eigen::Vector3d& origin() const { return origin_; }
  const std::vector<detail::MomentNode>& nodes() const { return nodes_; }
  const std::vector<detail::SurfaceMoments>& node_moments() const { return node_moments_; }
  const std::vector<detail::TriangleCorners>& corners() const { return corners_; }  // not on flat faces
  const std::vector<detail::FaceEdge>& face_edges() const { return edges_; }
  const std::vector<detail::SectionSegment>& midship_section() const { return section_; }
  // The deck edge, as points in ship axes: the hull from its aft end to the FP (x = Lpp; the mesh's forward
  // end without an Lpp) cut into 200 equal strips, on each side (y >= 0 port, y <= 0 starboard) the vertex
  // of the deck that lies furthest out and up (largest z + |y|), a vertex of the deck being one of a
  // triangle that faces up within 60° (n_z >= 0.5: flat, cambered or sheered). That is the corner of the
  // deck and the side shell, (±B/2, D) for a box, and the top of the stem or transom at the ends. A strip
  // without such a vertex gives none; a bulb forward of the FP is outside the strips (the top of a bulb
  // faces up too), a stern overhang inside. Along a straight edge between two of these points the height
  // over any plane is linear, so the least height is at one of them.
  const std::vector<Eigen::Vector3d>& deck_edge() const { return deck_edge_; }

 private:
  TriangleMesh mesh_;
  HullParticulars particulars_;
  Eigen::Vector3d origin_, box_min_, box_max_;
  double total_volume_m3_ = 0.0;
  std::vector<detail::MomentNode> nodes_;
  std::vector<detail::SurfaceMoments> node_moments_;
  std::vector<detail::TriangleCorners> corners_;
  std::vector<detail::FaceEdge> edges_;
  std::vector<detail::SectionSegment> section_;
  std::vector<Eigen::Vector3d> deck_edge_;
};

// Builds a Hull from a mesh that may still need validation (throws MeshError naming `source`).
Hull make_hull(TriangleMesh mesh, const HullParticulars& particulars, const std::string& source,
               std::vector<std::string>* warnings = nullptr);

// Particulars from the mesh extents (length_is_lpp false): Lpp = x extent (AP at the mesh's aft end must be x
// = 0 for drafts to mean what interfaces.md says), B = y extent, D = z extent, reference at Lpp/2.
HullParticulars particulars_from_extent(const TriangleMesh& mesh);

}  // namespace floodline::hull
