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

// What validation found. `errors` non-empty means the mesh cannot be a hull; `warnings` are repairs made
// (e.g. an inverted mesh re-oriented outward).
struct MeshCheck {
  std::vector<std::string> errors;
  std::vector<std::string> warnings;
  bool ok() const { return errors.empty(); }
};

// Validates a hull mesh with CGAL Polygon Mesh Processing: no degenerate triangles, manifold and
// consistently oriented, closed, free of self-intersections, outward oriented (an inverted mesh is flipped
// in place and reported as a warning).
MeshCheck check_and_orient_mesh(TriangleMesh& mesh);

// Same, but throws MeshError naming `source` and the first defect; warnings are appended to `warnings`.
void validate_hull_mesh(TriangleMesh& mesh, const std::string& source, std::vector<std::string>* warnings);

// Signed enclosed volume by the divergence theorem (positive for an outward-oriented closed mesh).
double enclosed_volume_m3(const TriangleMesh& mesh);

}  // namespace floodline::hull
