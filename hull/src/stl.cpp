// Reading STL, the format design tools export hulls in, binary and ASCII. CGAL's reader merges points
// through a std::map and took half of the time of loading a 28 800-triangle hull (62 ms of 121 ms,
// bench_hull BM_ReadMesh28k); this one is a single pass with a hash of the coordinates' bits.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "floodline/base/error.hpp"
#include "stl.hpp"

namespace floodline::hull::detail {
namespace {

struct PointKey {
  std::uint64_t x, y, z;
  bool operator==(const PointKey&) const = default;
};
struct PointHash {
  std::size_t operator()(const PointKey& k) const noexcept {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= k.y + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= k.z + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// Vertices by first appearance, exact duplicates merged (+0 and −0 are one point).
class VertexMerger {
 public:
  explicit VertexMerger(std::size_t triangles, TriangleMesh& mesh) : mesh_(mesh) {
    index_.reserve(triangles);
    mesh_.vertices.reserve(triangles / 2 + 3);
    mesh_.triangles.reserve(triangles);
  }
  std::int32_t add(double x, double y, double z) {
    const PointKey key{bits(x), bits(y), bits(z)};
    auto [it, inserted] = index_.try_emplace(key, static_cast<std::int32_t>(mesh_.vertices.size()));
    if (inserted) mesh_.vertices.emplace_back(x, y, z);
    return it->second;
  }

 private:
  static std::uint64_t bits(double v) {
    if (v == 0.0) v = 0.0;
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  TriangleMesh& mesh_;
  std::unordered_map<PointKey, std::int32_t, PointHash> index_;
};

std::string facet_text(std::size_t f) {
  return "facet " + std::to_string(f + 1);
}

TriangleMesh read_binary(const std::string& path, const std::string& bytes, std::uint32_t count) {
  TriangleMesh mesh;
  VertexMerger merge(count, mesh);
  const char* p = bytes.data() + 84;
  for (std::uint32_t f = 0; f < count; ++f, p += 50) {
    std::array<std::int32_t, 3> t{};
    for (int k = 0; k < 3; ++k) {
      float c[3];
      std::memcpy(c, p + 12 + 12 * k, sizeof c);
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
        throw InputError(path, facet_text(f) + " has a non-finite coordinate",
                         "replace NaN or infinite coordinates");
      t[static_cast<std::size_t>(k)] = merge.add(c[0], c[1], c[2]);
    }
    mesh.triangles.push_back(t);
  }
  return mesh;
}

// ASCII: `solid … facet normal … outer loop vertex x y z (x3) endloop endfacet … endsolid`. Only the
// vertex lines carry geometry; a facet of other than three vertices is an error.
TriangleMesh read_ascii(const std::string& path, const std::string& text) {
  TriangleMesh mesh;
  VertexMerger merge(text.size() / 200, mesh);
  std::size_t line = 1, in_facet = 0;
  std::array<std::int32_t, 3> t{};
  const char* p = text.data();
  const char* end = p + text.size();
  auto skip_space = [&] {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) {
      if (*p == '\n') ++line;
      ++p;
    }
  };
  auto word = [&] {
    skip_space();
    const char* s = p;
    while (p < end && !(*p == ' ' || *p == '\t' || *p == '\r' || *p == '\n')) ++p;
    return std::string_view(s, static_cast<std::size_t>(p - s));
  };
  auto where = [&] { return path + ":" + std::to_string(line); };
  while (true) {
    const std::string_view w = word();
    if (w.empty()) break;
    if (w == "vertex") {
      double c[3];
      for (double& v : c) {
        skip_space();
        auto r = std::from_chars(p, end, v);
        if (r.ec != std::errc() || !std::isfinite(v))
          throw InputError(where(), "a vertex needs three finite numbers", "export the mesh again");
        p = r.ptr;
      }
      if (in_facet == 3)
        throw InputError(where(), "a facet has more than three vertices", "export triangles");
      t[in_facet++] = merge.add(c[0], c[1], c[2]);
    } else if (w == "endfacet") {
      if (in_facet != 3)
        throw InputError(where(), "a facet has fewer than three vertices", "export triangles");
      mesh.triangles.push_back(t);
      in_facet = 0;
    }
  }
  if (mesh.triangles.empty())
    throw InputError(path, "no facets in the ASCII STL file",
                     "export the hull again as a closed triangle mesh");
  return mesh;
}

}  // namespace

TriangleMesh read_stl(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw InputError(path, "the mesh file cannot be read", "check the file");
  // Binary when the size matches the facet count of the header; some binary files begin with "solid" too.
  if (bytes.size() >= 84) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, sizeof count);
    if (bytes.size() == 84 + 50 * static_cast<std::uint64_t>(count)) {
      if (count == 0) throw InputError(path, "the STL file has no facets", "export the hull again");
      return read_binary(path, bytes, count);
    }
  }
  if (bytes.compare(0, 5, "solid") == 0) return read_ascii(path, bytes);
  throw InputError(path, "could not read a polygon mesh from the file (malformed stl)",
                   "export the hull again as a closed triangle mesh (binary STL: 84 + 50 bytes per facet)");
}

}  // namespace floodline::hull::detail
