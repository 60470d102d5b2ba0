#pragma once
// Triangle meshes and the ways to make one: lofting stations (offsets tables, Wigley, box) and reading files.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace floodline::hull {

// An indexed triangle mesh. A hull mesh is closed, manifold and oriented with outward normals
// (counter-clockwise seen from outside). Coordinates in metres, ship axes (interfaces.md): x forward from
// the AP, y to port, z up from the baseline.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<std::int32_t, 3>> triangles;
};

// One transverse section of a hull given by its port half: points from the keel up to the deck, z strictly
// increasing, half-breadth y >= 0. The hull is symmetric about y = 0.
struct Station {
  double x_m = 0.0;
  std::vector<double> z_m;
  std::vector<double> half_breadth_m;
};

// Builds the closed, outward-oriented mesh of a hull given by stations in increasing x: both sides, the
// bottom and deck strips, and the end closures (a transom where an end station has breadth). Points on the
// centreline (half-breadth 0) are shared by both sides, so knife edges (keel, stem) stay manifold.
// Stations may have different numbers of points. Throws InputError naming the station on bad data
// (x not increasing, z not increasing, negative or non-finite values, fewer than two stations or points).
TriangleMesh loft_stations(const std::vector<Station>& stations, const std::string& source = "stations");

// Exact box [0, L] x [-B/2, B/2] x [0, D]: 12 triangles, exact hydrostatics to round-off.
TriangleMesh make_box_mesh(double length_m, double breadth_m, double depth_m);

// Wigley hull y = (B/2)(1 - (2 xi)^2)(1 - (zeta/T)^2) below the design waterline T, vertical sides above it
// up to the deck at D; xi = x/L - 1/2, zeta = T - z. Stations equally spaced in x, waterlines equally spaced
// in z from keel to T, plus the deck line (verification.md §2).
struct WigleyParameters {
  double length_m = 100.0, breadth_m = 10.0, draft_m = 6.25, depth_m = 10.0;
  int stations = 81, waterlines = 41;
};
std::vector<Station> wigley_stations(const WigleyParameters& p);
TriangleMesh make_wigley_mesh(const WigleyParameters& p);

// Reads STL (ASCII or binary), OBJ, OFF or PLY into a triangle mesh; polygons are fan-triangulated,
// duplicate points merged. Throws InputError if the file is missing, unreadable or of an unknown format.
TriangleMesh read_mesh_file(const std::string& path);

// Writes a mesh as binary STL, OBJ, OFF or PLY (by the extension) with CGAL's writers, 17 significant
// digits where the format is text (binary STL holds single-precision floats: about 7 digits). Throws
// InputError naming `path` when it cannot be written.
void write_mesh_file(const TriangleMesh& mesh, const std::string& path);

// The frame a mesh file is drawn in (ship file `hull: {units, axes, origin_m}`, docs/ship-file.md): its
// length unit, the direction of each of its axes, and where the ship's origin (AP, centreline, baseline)
// lies in the file's axes after the unit is applied.
struct MeshFrame {
  double metres_per_unit = 1.0;  // m 1, mm 0.001, ft 0.3048
  bool x_forward = true, y_port = true, z_up = true;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();
};
// Moves a mesh from its file's frame into ship axes: p_ship = S (u p_file − origin_m) with u the unit and
// S = diag(±1) the axis directions. A frame that mirrors (an odd number of flipped axes) also reverses the
// triangles' winding, so an outward mesh stays outward.
void to_ship_axes(TriangleMesh& mesh, const MeshFrame& frame);

// What repair_mesh changed. Counts are of triangles or vertices as named; `changes` says each kind of
// change with where it was (ship axes, m); the volumes are the divergence-theorem volume of the surface as
// read and as repaired (a doubly covered region counts twice before the repair).
struct MeshRepair {
  std::size_t vertices_welded = 0;               // merged with a vertex closer than the weld tolerance
  std::size_t degenerate_triangles_removed = 0;  // zero area (repeated or collinear corners)
  std::size_t duplicate_triangles_removed = 0;   // the same three corners as another triangle
  std::size_t vertices_split = 0;                // non-manifold vertices or edges made manifold
  std::size_t edges_stitched = 0;                // border edges joined to their twin
  std::size_t components_united = 0;             // closed parts that overlapped, joined by a Boolean union
  std::size_t self_intersections_before = 0, self_intersections_after = 0;  // pairs of triangles
  double volume_before_m3 = 0.0, volume_after_m3 = 0.0;
  std::vector<std::string> changes;
  bool changed() const { return !changes.empty(); }
};

// Repairs a mesh as design tools export it, with CGAL Polygon Mesh Processing, in this order: welds
// vertices closer than `weld_tolerance_m` (small gaps), removes degenerate triangles, removes duplicate
// triangles (both of a pair facing opposite ways: an internal double wall that encloses nothing), makes
// non-manifold vertices and edges manifold and orients the surface, stitches borders, unites closed parts
// that overlap (coplanar overlapping faces, a hull exported as two halves), and removes the remaining
// self-intersections locally (CGAL's remove_self_intersections: the faces involved are cut out and the hole
// refilled). The result still has to pass check_and_orient_mesh; what could not be repaired stays for it to
// report. Deterministic: the same mesh gives the same result.
MeshRepair repair_mesh(TriangleMesh& mesh, double weld_tolerance_m);

// What validation found. `errors` non-empty means the mesh cannot be a hull; `warnings` are repairs made
// (e.g. an inverted mesh re-oriented outward).
struct MeshCheck {
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  bool ok() const { return errors.empty(); }
};

// Validates a hull mesh with CGAL Polygon Mesh Processing: no degenerate triangles, manifold and
// consistently oriented, closed, free of self-intersections, outward oriented (an inverted mesh is flipped
// in place and reported as a warning). An error names the kind of defect, how many there are and the first
// few with their triangle numbers (1-based, in the order of the file) and coordinates (ship axes, m).
MeshCheck check_and_orient_mesh(TriangleMesh& mesh);

// Same, but throws MeshError naming `source` and the defects, with the advice to give `repair: true`;
// warnings are appended to `warnings`.
void validate_hull_mesh(TriangleMesh& mesh, const std::string& source, std::vector<std::string>* warnings);

// Signed enclosed volume by the divergence theorem (positive for an outward-oriented closed mesh).
double enclosed_volume_m3(const TriangleMesh& mesh);

}  // namespace floodline::hull
