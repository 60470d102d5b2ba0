#pragma once
// Design studies: the subdivision as something you change. A study parameter is a plane of the
// arrangement — a transverse bulkhead, a longitudinal bulkhead in some zones, or a deck — that moves with
// every box compartment face and damage-zone limit on it. A variant is the base ship with each parameter
// at a value; the study evaluates the attained index of variants (a sweep) or searches for the best one
// (NLopt), reusing the flooding calculations that a change leaves untouched (regulations::FloodingCache).
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "floodline/engine/calibration.hpp"
#include "floodline/engine/ship.hpp"
#include "floodline/regulations/probabilistic.hpp"

namespace floodline::engine {

enum class PlaneKind { transverse_bulkhead, longitudinal_bulkhead, deck };
const char* to_string(PlaneKind k);

struct StudyParameter {
  std::string name;
  PlaneKind kind = PlaneKind::transverse_bulkhead;
  double base_m =
      0.0;  // the plane in the base design: x (transverse), |y| (longitudinal, both sides), z (deck)
  int first_zone = 0, last_zone = 0;    // longitudinal: the damage zones it spans (1-based); 0: all the ship
  double lower_m = 0.0, upper_m = 0.0;  // the range a sweep or an optimisation may move it over
  std::string where;                    // file:line, for messages
};

// What a parameter moves in the base ship: box faces lying on its plane (within 1e-6 m), the vertices of
// mesh compartments' triangles lying on it and, for a transverse bulkhead, the damage-zone limit there.
struct PlaneMembers {
  std::vector<std::pair<std::size_t, BoxFace>> faces;  // compartment index, face
  // Mesh compartments with a face on the plane: compartment index, and the indices into its own mesh of
  // the vertices of its triangles that lie on the plane (those move with it; every other vertex stays).
  std::vector<std::pair<std::size_t, std::vector<std::int32_t>>> mesh_vertices;
  int zone_limit = -1;  // index into zones_x_m, -1 if none
};
// Throws InputError (naming the parameter) when nothing lies on the plane or the zones of a longitudinal
// bulkhead are not the ship's.
PlaneMembers plane_members(const Ship& ship, const StudyParameter& p);

enum class KeepTanks { fraction, volume };  // what a tank whose geometry changes keeps of its content

// The base ship with each parameter at its value (values in the parameters' order): the faces and zone
// limits on each plane moved, the changed compartments carved again, their tank contents resolved again
// (as a fraction of the new capacity, or the same volume), the simple-form load cases resolved again.
// Damage cases, openings and tank fills keep naming the same compartments. A mesh compartment's vertices on
// a plane move with it and its mesh is clipped by the hull again. Throws InputError naming the parameter
// and the value when a compartment would vanish, overlap another, leave the hull or hold more than its
// capacity, a mesh compartment would fold (a vertex of it off the plane lies between the plane's base
// position and its new one, or the moved mesh intersects itself), or zone limits would no longer increase.
//
// The changed compartments are carved on `threads` threads (0: every core), the same compartments for any
// count. With `carvings`, a compartment carved before (same hull, name, type and box or mesh) is taken from
// it and each new carving is kept there: carving is a pure function of those, so the ship is the same bit for
// bit.
class CarvingCache;
Ship apply_study(const Ship& base, const std::vector<StudyParameter>& parameters,
                 const std::vector<double>& values, KeepTanks keep = KeepTanks::fraction,
                 CarvingCache* carvings = nullptr, int threads = 0);

// The compartments the variants of a study have carved, for its other variants: a sweep's check of every
// point's geometry and then its evaluations build each variant twice (floodline study), and grid points
// share each plane's positions. An entry is stored under a fingerprint of everything carve_compartment
// reads (the hull's mesh and particulars, the compartment's name, type and box or own mesh) and is what
// carving again gives, to the bit. Bounded by the bytes its compartments hold (their meshes and moment
// trees); once full, new carvings are not kept, which changes nothing but the time. Safe to share between
// threads.
class CarvingCache {
 public:
  explicit CarvingCache(std::size_t max_bytes = std::size_t{256} << 20);
  ~CarvingCache();
  CarvingCache(const CarvingCache&) = delete;
  CarvingCache& operator=(const CarvingCache&) = delete;
  std::size_t size() const;   // compartments kept
  std::size_t bytes() const;  // what they hold, as counted against max_bytes
  std::uint64_t hits() const;
  std::uint64_t misses() const;
  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

// How the points of a sweep are laid out.
struct SweepSpec {
  enum class Kind { grid, list, lhs } kind = Kind::grid;
  std::vector<std::pair<std::string, int>> grid;  // parameter name, points over its range (others at base)
  std::vector<std::vector<std::pair<std::string, double>>> list;  // points by name (others at base)
  int lhs_samples = 0;                                            // Latin hypercube over all parameters
  std::uint64_t lhs_seed = 1;
  std::string where;
};
// The sweep's points, each a value per parameter (in the parameters' order); deterministic (the Latin
// hypercube from its seed by a fixed generator, the same on every platform). Throws InputError naming the
// sweep for a name that is not a parameter, a count < 1, a value outside its parameter's range.
std::vector<std::vector<double>> sweep_points(const std::vector<StudyParameter>& parameters,
                                              const SweepSpec& sweep);

enum class Objective { maximise_attained_index, minimise_parameter, maximise_parameter };
struct OptimiseSpec {
  Objective objective = Objective::maximise_attained_index;
  std::string parameter;           // minimise/maximise this parameter
  bool subject_to_passes = false;  // A ≥ R and each partial index ≥ its floor (Reg. 6)
  int max_evaluations = 60;
  double x_tolerance_m = 1e-3;
  std::string where;
};

struct Study {
  std::string ship_path;  // as resolved against the study file
  std::vector<StudyParameter> parameters;
  std::optional<SweepSpec> sweep;
  std::optional<OptimiseSpec> optimise;
  KeepTanks keep = KeepTanks::fraction;
};

// One evaluated variant.
struct StudyPoint {
  std::vector<double> values;  // per parameter
  bool valid = true;           // false: the geometry is impossible (message says why); no index
  std::string message;
  regulations::IndexStatus status = regulations::IndexStatus::computed;
  double attained_index = 0.0, required_index = 0.0;
  double partial[3] = {0.0, 0.0, 0.0};  // ds, dp, dl
  double floor[3] = {0.0, 0.0, 0.0};
  bool passes = false;
  std::string reason;
  int evaluations = 0, evaluations_reused = 0;
  double seconds = 0.0;
};

// Evaluates one variant: the index of apply_study(base, ...), through `cache` when given. Bad geometry is
// a point with valid = false (its message names the parameter and value), not an exception.
// `carvings` as for apply_study (its compartments carved on options.threads).
StudyPoint evaluate_variant(const Ship& base, const std::vector<StudyParameter>& parameters,
                            const std::vector<double>& values, KeepTanks keep,
                            regulations::FloodingCache* cache, const regulations::IndexOptions& options,
                            CarvingCache* carvings = nullptr);

// The base values of the parameters (where each plane lies in the base ship).
std::vector<double> base_values(const std::vector<StudyParameter>& parameters);

struct OptimiseResult {
  bool found = false;  // a feasible point (for subject_to passes) was evaluated
  std::string message;
  std::string algorithm;  // "COBYLA" or "BOBYQA"
  StudyPoint best;
  std::vector<StudyPoint> history;  // every evaluation, in order
};
// NLopt: COBYLA when the objective is subject to `passes`, BOBYQA otherwise; bounds from the ranges,
// start at the base design. Deterministic (same problem, same path). `carvings` as for evaluate_variant.
OptimiseResult optimise_study(const Ship& base, const Study& study, regulations::FloodingCache* cache,
                              const regulations::IndexOptions& options,
                              const std::function<void(const StudyPoint&)>& on_point = {},
                              CarvingCache* carvings = nullptr);

}  // namespace floodline::engine
