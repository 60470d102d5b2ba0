#pragma once
// STL reading for read_mesh_file (hull/src/stl.cpp).
#include <string>

#include "floodline/hull/mesh.hpp"

namespace floodline::hull::detail {
// Binary or ASCII STL; exact duplicate points merged, vertices numbered by first appearance. Throws
// InputError naming the file (and the line, for ASCII) on malformed content.
TriangleMesh read_stl(const std::string& path);
}  // namespace floodline::hull::detail
