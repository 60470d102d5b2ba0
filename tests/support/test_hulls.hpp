#pragma once
// Hull fixtures shared by the tests.
#include <unistd.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "floodline/hull/equilibrium.hpp"
#include "floodline/hull/hull.hpp"
#include "floodline/hull/hydrostatics.hpp"
#include "floodline/hull/mesh.hpp"

namespace floodline::testing {

inline hull::Hull box_barge() {  // verification.md §1
  return hull::Hull(hull::make_box_mesh(100, 20, 10), {100, 20, 10, 50});
}

inline hull::Hull wigley(int stations = 81, int waterlines = 41) {  // verification.md §2
  hull::WigleyParameters p;
  p.stations = stations;
  p.waterlines = waterlines;
  return hull::Hull(hull::make_wigley_mesh(p), {p.length_m, p.breadth_m, p.depth_m, 0.5 * p.length_m});
}

// A ship-like asymmetric-free hull with a transom, flare, rising floor and sheer: stations of varying point
// counts, so lofting has to triangulate unequal strips.
inline std::vector<hull::Station> transom_stations() {
  std::vector<hull::Station> st;
  const int n = 25;
  for (int i = 0; i < n; ++i) {
    const double x = 120.0 * i / (n - 1);
    const double xi = x / 120.0;
    const double full = xi < 0.7 ? 1.0 : 1.0 - std::pow((xi - 0.7) / 0.3, 2);  // fine bow
    const double aft = xi < 0.15 ? 0.75 + 0.25 * xi / 0.15 : 1.0;              // transom keeps breadth
    hull::Station s;
    s.x_m = x;
    const int pts = 6 + (i % 3);
    const double keel = xi < 0.1 ? 2.0 * (0.1 - xi) / 0.1 : 0.0;  // rising aft keel
    const double deck = 12.0 + 1.5 * std::pow(xi - 0.4, 2);       // sheer
    for (int k = 0; k < pts; ++k) {
      const double f = static_cast<double>(k) / (pts - 1);
      const double z = keel + (deck - keel) * f;
      double y = 8.0 * full * aft * std::sqrt(std::sin(0.5 * 3.14159265358979 * std::min(1.0, f * 1.6)));
      if (k == 0) y = i == n - 1 ? 0.0 : 0.5 * full;  // flat of bottom narrowing to the stem
      if (i == n - 1) y = 0.0;                        // stem
      s.z_m.push_back(z);
      s.half_breadth_m.push_back(y);
    }
    st.push_back(s);
  }
  return st;
}

inline hull::Hull transom_hull() {
  hull::TriangleMesh m = hull::loft_stations(transom_stations());
  return hull::Hull(m, hull::particulars_from_extent(m));
}

inline hull::TriangleMesh translated(hull::TriangleMesh m, const Eigen::Vector3d& d) {
  for (auto& v : m.vertices) v += d;
  return m;
}

// Each triangle split into four at its edge midpoints: the same surface, a different mesh.
inline hull::TriangleMesh refined(const hull::TriangleMesh& m) {
  hull::TriangleMesh r;
  r.vertices = m.vertices;
  std::map<std::pair<int, int>, int> mid;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    const int idx = static_cast<int>(r.vertices.size());
    r.vertices.push_back(0.5 *
                         (m.vertices[static_cast<std::size_t>(a)] + m.vertices[static_cast<std::size_t>(b)]));
    mid[key] = idx;
    return idx;
  };
  for (const auto& t : m.triangles) {
    const int a = t[0], b = t[1], c = t[2];
    const int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    r.triangles.push_back({a, ab, ca});
    r.triangles.push_back({ab, b, bc});
    r.triangles.push_back({ca, bc, c});
    r.triangles.push_back({ab, bc, ca});
  }
  return r;
}

// A box [lo, hi] whose faces are grids of n[0] x n[1] x n[2] cells (two triangles each), outward: the same
// solid as make_box_mesh with another triangulation, so two of them can share a face triangulated
// differently.
inline hull::TriangleMesh grid_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                   std::array<int, 3> n) {
  hull::TriangleMesh m;
  std::map<std::array<int, 3>, int> index;
  auto vertex = [&](std::array<int, 3> g) {
    auto it = index.find(g);
    if (it != index.end()) return it->second;
    Eigen::Vector3d p;
    for (int k = 0; k < 3; ++k)
      p[k] = lo[k] + (hi[k] - lo[k]) * g[static_cast<std::size_t>(k)] / n[static_cast<std::size_t>(k)];
    const int i = static_cast<int>(m.vertices.size());
    m.vertices.push_back(p);
    index[g] = i;
    return i;
  };
  // For the face normal to +axis (or −axis), u and v are the other two axes in right-handed order.
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      for (int i = 0; i < n[static_cast<std::size_t>(u)]; ++i)
        for (int j = 0; j < n[static_cast<std::size_t>(v)]; ++j) {
          auto g = [&](int di, int dj) {
            std::array<int, 3> c{};
            c[static_cast<std::size_t>(axis)] = side ? n[static_cast<std::size_t>(axis)] : 0;
            c[static_cast<std::size_t>(u)] = i + di;
            c[static_cast<std::size_t>(v)] = j + dj;
            return vertex(c);
          };
          const int a = g(0, 0), b = g(1, 0), c = g(1, 1), d = g(0, 1);
          if (side) {
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({a, c, d});
          } else {
            m.triangles.push_back({a, c, b});
            m.triangles.push_back({a, d, c});
          }
        }
    }
  return m;
}

// Two meshes as one file holds them (no vertex shared).
inline hull::TriangleMesh joined(const hull::TriangleMesh& a, const hull::TriangleMesh& b) {
  hull::TriangleMesh m = a;
  const auto off = static_cast<std::int32_t>(a.vertices.size());
  m.vertices.insert(m.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) m.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
  return m;
}

// The transom hull (it trims as it heels) with two partly filled tanks: a wing tank 40 % full of sea water
// and a forward tank 70 % full of oil, G off the centreline.
struct TransomWithTanks {
  ::floodline::hull::Hull hull = transom_hull();
  ::floodline::hull::Hull wing{grid_box({40, 1, 3}, {70, 4.5, 10}, {3, 2, 2}), {30, 3.5, 7, 15}};
  ::floodline::hull::Hull fore{grid_box({75, -3.5, 2}, {90, 3.5, 5}, {2, 2, 1}), {15, 7, 3, 7.5}};
  ::floodline::hull::FloatingBody body;
  TransomWithTanks() {
    const ::floodline::hull::Hydrostatics h = ::floodline::hull::hydrostatics(hull, {6.0, 0.0, 0.0}, {});
    const double wing_t = 0.4 * wing.total_volume_m3() * 1.025, fore_t = 0.7 * fore.total_volume_m3() * 0.85;
    body.hull = &hull;
    body.liquids = {{&wing, 0.4 * wing.total_volume_m3(), 1.025},
                    {&fore, 0.7 * fore.total_volume_m3(), 0.85}};
    body.fixed = {h.displacement_t - wing_t - fore_t, {h.lcb_m, -0.3, 5.0}};
  }
  TransomWithTanks(const TransomWithTanks&) = delete;  // the body points into this object
};

// A folder of this test process's own: CTest runs the tests of one binary as separate processes in
// parallel, and two of them writing the same file was a race (a test read another's half-written ship).
// Removed with everything in it when the process ends (one folder per test process had left thousands in
// /tmp after a few runs); FLOODLINE_KEEP_TEST_FILES=1 keeps them, to look at what a failing test wrote.
inline std::filesystem::path temp_dir(const std::string& name) {
  struct Created {
    std::vector<std::filesystem::path> dirs;
    ~Created() {
      const char* keep = std::getenv("FLOODLINE_KEEP_TEST_FILES");
      if (keep && *keep && std::string(keep) != "0") return;
      for (const auto& d : dirs) {
        std::error_code ec;  // a folder already gone is not an error at exit
        std::filesystem::remove_all(d, ec);
      }
    }
  };
  static Created created;
  auto d = std::filesystem::temp_directory_path() /
           ("floodline-test-" + name + "-" + std::to_string(static_cast<long>(::getpid())));
  std::filesystem::create_directories(d);
  if (std::find(created.dirs.begin(), created.dirs.end(), d) == created.dirs.end()) created.dirs.push_back(d);
  return d;
}

}  // namespace floodline::testing
