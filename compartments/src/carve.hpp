#pragma once
// Private: the CGAL boolean behind a plain interface.
#include "floodline/hull/mesh.hpp"

namespace floodline::compartments::detail {
// a ∩ b for closed, outward-oriented meshes; false if CGAL cannot compute it (e.g. self-intersections).
bool intersect_closed_meshes(const hull::TriangleMesh& a, const hull::TriangleMesh& b,
                             hull::TriangleMesh* out);
}  // namespace floodline::compartments::detail
