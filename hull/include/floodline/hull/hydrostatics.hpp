#pragma once
// Exact hydrostatics of a closed hull mesh cut by a plane (divergence theorem, triangle-by-triangle
// clipping). No CGAL and no allocation in this path.
#include <Eigen/Core>
#include <array>
#include <optional>

#include "floodline/base/environment.hpp"
#include "floodline/hull/hull.hpp"

namespace floodline::hull {

// Physical constants, passed explicitly (conventions.md §6).
using Environment = floodline::Environment;  // floodline/base/environment.hpp

// A waterplane in naval-architecture terms: draft at x_reference on the centreline, heel (positive
// starboard down), trim = draft at AP - draft at FP (positive by the stern). Drafts perpendicular to the
// baseline. Its plane is z = T - (trim/Lpp)(x - x_ref) - y tan(heel) in ship axes.
struct Waterplane {
  double draft_m = 0.0;
  double heel_rad = 0.0;
  double trim_m = 0.0;
};

// The same plane as attitude angles, valid at any heel (also 90° and beyond): the upward unit normal in
// ship axes is n = (sin t, cos t sin h, cos t cos h) with h the heel and t the trim angle
// (tan t = cos h · trim/Lpp); points with n·p < offset are under water.
struct Attitude {
  double heel_rad = 0.0;
  double trim_angle_rad = 0.0;
  double offset_m = 0.0;  // n·p on the waterplane
};

Eigen::Vector3d attitude_normal(double heel_rad, double trim_angle_rad);

// The deck edge (Hull::deck_edge) against a waterplane: its least height above it along the normal (the
// vertical; negative: that deep under water) and the x extent of its points under it. No least height for a
// hull without a deck edge (no face looks up).
struct DeckFreeboard {
  std::optional<double> least_m;
  std::optional<std::array<double, 2>> immersed_x_m;
};
DeckFreeboard deck_freeboard(const Hull& hull, const Attitude& a);
Attitude to_attitude(const Waterplane& wp, const HullParticulars& hp);
// Inverse of to_attitude. With the ship on its side or on end (|cos| < 1e-9 of heel or trim angle), or
// trimmed past its end (|trim angle| > 90°, which to_attitude never gives), draft and trim are not defined:
// returns nothing there.
std::optional<Waterplane> to_waterplane(const Attitude& a, const HullParticulars& hp);

// Raw integrals of the immersed body and its waterplane, in ship axes (not relative to any origin).
struct ImmersedIntegrals {
  double volume_m3 = 0.0;
  Eigen::Vector3d volume_moment_m4 = Eigen::Vector3d::Zero();  // ∫ p dV
  double waterplane_area_m2 = 0.0;
  Eigen::Vector3d waterplane_moment_m3 = Eigen::Vector3d::Zero();  // ∫cap p dA
  Eigen::Matrix3d waterplane_second_m4 = Eigen::Matrix3d::Zero();  // ∫cap p pᵀ dA
  double wetted_area_m2 = 0.0;
};

// The kernel every solver calls: O(triangles near the waterline), allocation-free, deterministic.
ImmersedIntegrals integrate_immersed(const Hull& hull, const Eigen::Vector3d& normal, double offset_m);

enum class HydrostaticsStatus {
  floating,   // the plane cuts the hull
  submerged,  // the plane is above the whole hull: no waterplane
  dry,        // the plane is below the whole hull: nothing immersed
};
const char* to_string(HydrostaticsStatus s);

struct Hydrostatics {
  HydrostaticsStatus status = HydrostaticsStatus::dry;
  Waterplane waterplane;
  double volume_m3 = 0, displacement_t = 0;
  double lcb_m = 0, tcb_m = 0, kb_m = 0;  // centre of buoyancy (0 when dry)
  double waterplane_area_m2 = 0, lcf_m = 0, tcf_m = 0;
  double it_m4 = 0, il_m4 = 0;  // waterplane inertia about its centroid: transverse, longitudinal
  double bmt_m = 0, bml_m = 0, kmt_m = 0, kml_m = 0;
  double tpc_t_per_cm = 0;
  double mct_tm_per_cm = 0;  // Δ·BMl/(100 Lpp): the table value (KG unknown); see mct_tm_per_cm() with KG
  // The waterline's extent, both measured in the waterplane: Lwl along the plane's trace on the centreplane
  // y = 0, Bwl square to that trace (at heel, the breadth of the heeled waterplane: B/cos φ for a box).
  // 0 when there is no waterplane.
  double lwl_m = 0, bwl_m = 0;
  // Form coefficients on the basis naval architects use: length Lpp where the ship file gives it (or the
  // geometry defines it: box, Wigley, parametric), else Lwl; breadth Bwl at this draft; the draft at
  // x_reference (amidships). Cb = ∇/(L·Bwl·T), Cm = Am/(Bwl·T), Cp = ∇/(Am·L), Cwp = Awp/(L·Bwl).
  double cb = 0, cp = 0, cm = 0, cwp = 0;
  double basis_length_m = 0, basis_breadth_m = 0;
  bool basis_is_lpp = true;  // false: the basis length is Lwl
  double wetted_area_m2 = 0;
  double midship_area_m2 = 0;  // immersed section at x_reference
};

Hydrostatics hydrostatics(const Hull& hull, const Waterplane& wp, const Environment& env);

// How deep the hull's lowest point lies under the plane n·p = offset (n the upward unit normal): the draft
// of the keel's deepest point, measured square to the waterplane. Meaningful at any heel, where the draft at
// the centreline amidships is not (it goes negative once the centreline leaves the water). Branch and bound
// on the moment tree: O(log n) for a hull.
double deepest_point_depth_m(const Hull& hull, const Eigen::Vector3d& normal, double offset_m);

// Moment to change trim 1 cm with a known KG: Δ·GMl/(100 Lpp), GMl = KB + BMl - KG.
double mct_tm_per_cm(const Hydrostatics& h, double vcg_m, double length_m);

}  // namespace floodline::hull
