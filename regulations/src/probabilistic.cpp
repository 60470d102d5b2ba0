#include "floodline/regulations/probabilistic.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "floodline/base/constants.hpp"
#include "floodline/base/error.hpp"
#include "floodline/base/fingerprint.hpp"
#include "floodline/base/parallel.hpp"
#include "floodline/regulations/intermediate.hpp"

namespace floodline::regulations {

namespace fc = compartments;

const char* to_string(DamageSide s) {
  switch (s) {
    case DamageSide::starboard:
      return "starboard";
    case DamageSide::port:
      return "port";
    case DamageSide::both:
      return "both";
  }
  return "unknown";
}

void SubdivisionData::validate() const {
  if (!(ls_m > 0)) throw InputError("ship.subdivision_length_m", "Ls must be positive", "give Ls in metres");
  if (!(breadth_m > 0)) throw InputError("ship.breadth_m", "B must be positive", "give B in metres");
  if (zones_x_m.size() < 2)
    throw InputError("subdivision.zones_x_m", "needs at least two zone limits",
                     "list the aft and forward terminals");
  for (std::size_t k = 1; k < zones_x_m.size(); ++k)
    if (!(zones_x_m[k] > zones_x_m[k - 1]))
      throw InputError("subdivision.zones_x_m",
                       "zone limits must increase; limit " + std::to_string(k + 1) + " (" +
                           short_number(zones_x_m[k]) + " m) is not above the one before",
                       "list the limits from aft to forward");
  const double span = zones_x_m.back() - zones_x_m.front();
  if (std::abs(span - ls_m) > 1e-6 * ls_m)
    throw InputError("subdivision.zones_x_m",
                     "the zones span " + short_number(span) + " m but Ls is " + short_number(ls_m) + " m",
                     "the first limit is the aft terminal and the last the forward terminal of Ls");
  if (type == ShipType::passenger) {
    if (edition == Edition::solas2020 && !persons_on_board)
      throw InputError("subdivision.persons_on_board",
                       "a passenger ship needs its persons on board (SOLAS 2020 R)",
                       "give subdivision.persons_on_board");
    if (edition == Edition::solas2009 && !(persons_n1 && persons_n2))
      throw InputError("subdivision.persons", "a passenger ship needs N1 and N2 (SOLAS 2009 R)",
                       "give subdivision.persons: {n1, n2}");
  }
  for (std::size_t i = 0; i < immersion_limits.size(); ++i) {
    const ImmersionLimit& l = immersion_limits[i];
    const std::string at = "subdivision.immersion_limits[" + std::to_string(i) + "]";
    if (l.name.empty()) throw InputError(at + ".name", "an immersion limit needs a name", "name it");
    for (std::size_t j = 0; j < i; ++j)
      if (immersion_limits[j].name == l.name)
        throw InputError(at + ".name", "immersion limit '" + l.name + "' is defined twice", "rename one");
    if (l.points_m.empty())
      throw InputError(at + ".points_m", "immersion limit '" + l.name + "' has no points",
                       "give at least one point [x, y, z] in metres");
    for (const Eigen::Vector3d& p : l.points_m)
      if (!p.allFinite())
        throw InputError(at + ".points_m", "a point of immersion limit '" + l.name + "' is not finite",
                         "give [x, y, z] in metres");
  }
}

bool is_immersed(const ImmersionLimit& limit, const hull::Attitude& a) {
  const Eigen::Vector3d n = hull::attitude_normal(a.heel_rad, a.trim_angle_rad);
  return std::any_of(limit.points_m.begin(), limit.points_m.end(),
                     [&](const Eigen::Vector3d& p) { return n.dot(p) < a.offset_m; });
}

const ImmersionLimit* immersed_limit(const std::vector<ImmersionLimit>& limits, const hull::Attitude& a,
                                     bool every_stage_only) {
  for (const ImmersionLimit& l : limits)
    if ((!every_stage_only || l.stages == ImmersionStages::every_stage) && is_immersed(l, a)) return &l;
  return nullptr;
}

void IndexOptions::validate() const {
  if (threads < 0) throw InputError("threads", "must not be negative", "0 uses every core");
  if (!(gz_step_deg > 0) || !(gz_extent_deg > 0))
    throw InputError("GZ heels", "must be positive", "e.g. 1° to 60°");
}

double required_index(const SubdivisionData& d) {
  if (d.type == ShipType::cargo) return required_index_cargo(d.ls_m);
  if (d.edition == Edition::solas2020) return required_index_passenger_2020(*d.persons_on_board);
  return required_index_passenger_2009(d.ls_m, *d.persons_n1, *d.persons_n2);
}

std::string both_sides_warning(const std::string& asymmetry) {
  return "the compartments mirror each other about the centreline but " + asymmetry +
         ": the damage cases are computed on each side (SOLAS II-1/7.5)";
}

namespace {

// Each compartment's mirror image about the centreline (arrangement_is_symmetric), or nothing where one has
// none. `missing` is told the first without.
std::optional<std::vector<std::size_t>> mirror_compartments(const std::vector<fc::Compartment>& cs,
                                                            double breadth, std::string* missing = nullptr) {
  const double tol = 1e-6 * breadth;
  auto near = [&](double a, double b) { return std::abs(a - b) <= tol; };
  std::vector<std::size_t> mirror(cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const fc::Compartment& a = cs[i];
    bool found = false;
    for (std::size_t j = 0; j < cs.size() && !found; ++j) {
      const fc::Compartment& b = cs[j];
      found = near(a.bounds.x_m[0], b.bounds.x_m[0]) && near(a.bounds.x_m[1], b.bounds.x_m[1]) &&
              near(a.bounds.z_m[0], b.bounds.z_m[0]) && near(a.bounds.z_m[1], b.bounds.z_m[1]) &&
              near(a.bounds.y_m[0], -b.bounds.y_m[1]) && near(a.bounds.y_m[1], -b.bounds.y_m[0]) &&
              a.type == b.type && a.permeability.ds == b.permeability.ds &&
              a.permeability.dp == b.permeability.dp && a.permeability.dl == b.permeability.dl;
      if (found) mirror[i] = j;
    }
    if (!found) {
      if (missing) *missing = "compartment " + a.name + " has no mirror image about the centreline";
      return std::nullopt;
    }
  }
  return mirror;
}

}  // namespace

bool arrangement_is_symmetric(const std::vector<fc::Compartment>& cs, double breadth) {
  return mirror_compartments(cs, breadth).has_value();
}

std::string index_asymmetry(const fc::Arrangement& ship, const InitialConditions& ic,
                            const SubdivisionData& d) {
  std::string why;
  const auto mirror = mirror_compartments(ship.compartments, d.breadth_m, &why);
  if (!mirror) return why;
  const double tol = 1e-6 * d.breadth_m;
  auto mirrored = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::abs(a.x() - b.x()) <= tol && std::abs(a.y() + b.y()) <= tol && std::abs(a.z() - b.z()) <= tol;
  };
  auto room = [&](int k) { return k < 0 ? k : static_cast<int>((*mirror)[static_cast<std::size_t>(k)]); };
  for (const fc::Opening& o : ship.openings)
    if (std::none_of(ship.openings.begin(), ship.openings.end(), [&](const fc::Opening& m) {
          return mirrored(o.position_m, m.position_m) && o.kind == m.kind && room(o.leads_to) == m.leads_to;
        }))
      return "opening " + o.name + " has no mirror image about the centreline";
  for (const ImmersionLimit& l : d.immersion_limits)
    for (const Eigen::Vector3d& p : l.points_m)
      if (std::none_of(d.immersion_limits.begin(), d.immersion_limits.end(), [&](const ImmersionLimit& m) {
            return m.stages == l.stages &&
                   std::any_of(m.points_m.begin(), m.points_m.end(),
                               [&](const Eigen::Vector3d& q) { return mirrored(p, q); });
          }))
        return "immersion limit " + l.name + " has a point with no mirror image about the centreline";
  for (const fc::FloodOpening& o : d.flood_openings)
    if (std::none_of(d.flood_openings.begin(), d.flood_openings.end(), [&](const fc::FloodOpening& m) {
          const bool same = std::abs(o.x_m - m.x_m) <= tol && std::abs(o.y_m + m.y_m) <= tol &&
                            o.z_bottom_m == m.z_bottom_m && o.z_top_m == m.z_top_m &&
                            o.area_m2 == m.area_m2 && o.discharge_coefficient == m.discharge_coefficient &&
                            o.kind == m.kind && o.collapse_head_m == m.collapse_head_m;
          // A door's head acts from one side; water flows either way through the others.
          return same &&
                 ((room(o.from) == m.from && room(o.to) == m.to) ||
                  (o.kind != fc::FloodOpeningKind::door && room(o.from) == m.to && room(o.to) == m.from));
        }))
      return "flood opening " + o.name + " has no mirror image about the centreline";
  for (const fc::LoadingCondition* lc : {ic.ds, ic.dp, ic.dl}) {
    if (!lc) continue;
    for (const fc::TankFill& f : lc->tanks)
      if (f.volume_m3 > 0 && std::none_of(lc->tanks.begin(), lc->tanks.end(), [&](const fc::TankFill& m) {
            return m.tank == (*mirror)[f.tank] && m.density_t_per_m3 == f.density_t_per_m3 &&
                   std::abs(m.volume_m3 - f.volume_m3) <= 1e-6 * f.volume_m3;
          }))
        return "load case " + lc->name + " fills " + ship.compartments[f.tank].name +
               " but not its mirror image " + ship.compartments[(*mirror)[f.tank]].name + " alike";
    double mass = 0.0, moment = 0.0;
    for (const fc::MassItem& m : lc->items) {
      mass += m.mass_t;
      moment += m.mass_t * m.centre_m.y();
    }
    if (std::abs(moment) > tol * std::abs(mass))
      return "load case " + lc->name + " has its masses off the centreline (" +
             (mass != 0.0 ? "TCG " + short_number(moment / mass) + " m"
                          : "moment " + short_number(moment) + " t·m") +
             " without the tanks)";
  }
  return {};
}

namespace {

// Distances of a compartment's outboard and inboard faces from the shell of the damaged side, measured with
// the local shell half-breadth at ds. Penetration stops at the centreline (Reg. 7.6: no damage of transverse
// extent beyond B/2): a compartment wholly on the other side is out of reach, and an inboard face at or
// beyond the centreline is the centreline barrier, b = B/2.
struct Reach {
  double out_m, in_m;
};
Reach reach(const fc::Compartment& c, const fc::Placement& p, DamageSide side, double half_b, double tol) {
  const double hb = p.shell_half_breadth_m;
  const bool port = side == DamageSide::port;
  const double near_face = port ? c.bounds.y_m[1] : -c.bounds.y_m[0];  // toward the damaged shell, as +y
  const double far_face = port ? c.bounds.y_m[0] : -c.bounds.y_m[1];
  if (near_face <= tol) return {std::numeric_limits<double>::infinity(), half_b};  // wholly on the other side
  const double out = std::max(0.0, hb - near_face);
  const double in = far_face <= tol ? half_b : std::min(half_b, hb - far_face);
  return {out, in};
}

}  // namespace

// SOLAS II-1/7-1: the damage cases and their p, r.
std::vector<GeneratedCase> generate_cases(const std::vector<fc::Compartment>& cs,
                                          const std::vector<fc::Placement>& placements,
                                          const SubdivisionData& d, bool symmetric) {
  d.validate();
  const DensityCoefficients coeff = density_coefficients(d.ls_m);
  const int zones = static_cast<int>(d.zones_x_m.size()) - 1;
  const double half_b = 0.5 * d.breadth_m, tol = 1e-6 * d.breadth_m;
  std::vector<GeneratedCase> out;
  const std::vector<DamageSide> sides =
      symmetric ? std::vector<DamageSide>{DamageSide::both}
                : std::vector<DamageSide>{DamageSide::starboard, DamageSide::port};
  for (int j = 1; j <= zones; ++j)
    for (int n = 1; j + n - 1 <= zones; ++n)
      for (DamageSide side : sides) {
        std::vector<std::size_t> in_group;
        for (std::size_t i = 0; i < cs.size(); ++i)
          if (placements[i].last_zone >= j && placements[i].first_zone <= j + n - 1) in_group.push_back(i);
        // Longitudinal barriers: the inboard faces (seen from this side) of the group's compartments.
        std::vector<double> barriers;
        for (std::size_t i : in_group) {
          const double b = reach(cs[i], placements[i], side, half_b, tol).in_m;
          if (b > tol && b < half_b - tol) barriers.push_back(b);
        }
        std::sort(barriers.begin(), barriers.end());
        barriers.erase(
            std::unique(barriers.begin(), barriers.end(), [&](double a, double b) { return b - a <= tol; }),
            barriers.end());
        barriers.push_back(half_b);
        double previous = 0.0;
        for (std::size_t k = 0; k < barriers.size(); ++k) {
          GeneratedCase g;
          g.first_zone = j;
          g.last_zone = j + n - 1;
          g.side = side;
          g.barrier = static_cast<int>(k) + 1;
          g.b_m = barriers[k];
          g.b_previous_m = previous;
          g.p = p_zones_barrier(d.zones_x_m, j, n, g.b_m, previous, d.breadth_m, coeff);
          g.r = r_bracket(d.zones_x_m, j, n, g.b_m, previous, d.breadth_m, coeff);
          for (std::size_t i : in_group)
            if (reach(cs[i], placements[i], side, half_b, tol).out_m < g.b_m - tol)
              g.compartments.push_back(i);
          previous = barriers[k];
          if (g.p > 1e-15) out.push_back(std::move(g));
        }
      }
  return out;
}

// One distinct flooding calculation of the index and its outcome (named, not anonymous: the cache keeps
// them).
namespace index_detail {
struct Task {
  fc::Draught draught;
  std::vector<std::size_t> set;
  double s = 0.0;
  // What the case table reads of the governing variant's flooding (liquids lost or kept, Reg. 7-3.1,
  // whichever gave the lower s). Only these: the whole DamageResult, its GZ curve and equilibrium among it,
  // would make every cache hit copy some fifty heap blocks, and the cache keep them for up to a million
  // calculations.
  struct Figures {
    fc::DamageStatus status = fc::DamageStatus::no_equilibrium;
    double theta_e_rad = 0.0;
    double gz_max_m = 0.0, range_rad = 0.0;
    bool gz_stopped_at_targets = false;
    std::optional<double> deck_freeboard_m;
  } governing;
  double s_intermediate = 1.0;
  std::optional<double> equalisation_time_s;
  std::vector<std::size_t> final_set;
  std::string s_reason;  // what made s < 1 (empty at s = 1)
};
}  // namespace index_detail
using index_detail::Task;

namespace {

// A flooding calculation's inputs fingerprinted (floodline/base/fingerprint.hpp); a vector by its three
// numbers.
void add_vector(Fingerprint& f, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) f.number(v[k]);
}

// What the kernels read of a closed geometry: its triangles and flat faces' edges in tree order, its origin
// and its tree.
Fingerprint geometry_fingerprint(const hull::Hull& h) {
  Fingerprint f;
  add_vector(f, h.origin());
  f.word(h.corners().size());
  for (const auto& t : h.corners())
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k) f.number(t.v[v][k]);
  f.word(h.face_edges().size());
  for (const auto& e : h.face_edges())
    for (const double* p : {e.o, e.a, e.b})
      for (int k = 0; k < 3; ++k) f.number(p[k]);
  f.word(h.nodes().size());
  for (const auto& n : h.nodes()) {
    f.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(n.first)));
    f.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(n.count)));
    f.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(n.edge_count)));
  }
  const hull::HullParticulars& p = h.particulars();
  for (double v : {p.length_m, p.breadth_m, p.depth_m, p.x_reference_m}) f.number(v);
  return f;
}

Fingerprint compartment_fingerprint(const fc::Compartment& c) {
  Fingerprint f;
  f.text(c.name);
  f.word(static_cast<std::uint64_t>(c.type));
  for (double v : {c.permeability.ds, c.permeability.dp, c.permeability.dl, c.volume_m3}) f.number(v);
  for (const auto* r : {&c.bounds.x_m, &c.bounds.y_m, &c.bounds.z_m}) {
    f.number((*r)[0]);
    f.number((*r)[1]);
  }
  f.combine(geometry_fingerprint(c.geometry));
  return f;
}

}  // namespace

namespace index_detail {
using CacheKey = Fingerprint::Value;
using CacheKeyHash = FingerprintHash;
}  // namespace index_detail
using index_detail::CacheKey;
using index_detail::CacheKeyHash;

struct FloodingCache::Impl {
  std::size_t max_entries;
  mutable std::mutex mutex;
  // Each result is stored once, immutable and shared: a hit takes a reference under the lock and copies
  // the few figures out after it, so the index's threads do not queue behind each other's copies.
  std::unordered_map<CacheKey, std::shared_ptr<const Task>, CacheKeyHash> entries;
  std::uint64_t hits = 0, misses = 0;
  std::shared_ptr<const Task> find(const CacheKey& k) {
    std::lock_guard<std::mutex> lock(mutex);
    auto it = entries.find(k);
    if (it == entries.end()) return nullptr;
    ++hits;
    return it->second;
  }
  void store(const CacheKey& k, const Task& t) {
    auto stored = std::make_shared<const Task>(t);
    std::lock_guard<std::mutex> lock(mutex);
    ++misses;
    if (entries.size() >= max_entries) entries.clear();  // a bound on memory; correctness is unaffected
    entries.emplace(k, std::move(stored));
  }
};

FloodingCache::FloodingCache(std::size_t max_entries) : impl_(std::make_unique<Impl>()) {
  impl_->max_entries = std::max<std::size_t>(1, max_entries);
}
FloodingCache::~FloodingCache() = default;
std::size_t FloodingCache::size() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->entries.size();
}
std::uint64_t FloodingCache::hits() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->hits;
}
std::uint64_t FloodingCache::misses() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->misses;
}
void FloodingCache::clear() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->entries.clear();
}

namespace {

int draught_index(fc::Draught d) {
  return d == fc::Draught::ds ? 0 : d == fc::Draught::dp ? 1 : 2;
}

// Reg. 7-2.4.1.2: M_heel = max(M_passenger, M_wind, M_survivalcraft); the survival-craft moment (Reg.
// 7-2.4.1.2.3: davit-launched craft on the side of the heel swung out, fully loaded) is the designer's figure
// from the ship file. Passenger ships only.
double heeling_moment_tm(const SubdivisionData& d) {
  double m_heel = d.survival_craft_moment_tm;
  if (d.passengers) m_heel = std::max(m_heel, moment_passengers_tm(*d.passengers, d.breadth_m));
  if (d.lateral_area_m2 > 0)
    m_heel = std::max(m_heel, moment_wind_tm(d.lateral_area_m2, d.lateral_area_lever_m));
  return m_heel;
}

// Whether the set floods a ro-ro space (the SOLAS 2020 targets of a ro-ro passenger ship, Reg. 7-2.3).
bool involves_roro_space(const std::vector<std::size_t>& set, const std::vector<fc::Compartment>& cs) {
  return std::any_of(set.begin(), set.end(),
                     [&](std::size_t i) { return cs[i].type == fc::SpaceType::ro_ro; });
}

// SOLAS II-1/7-2: s of one flooding set from one initial condition.
// `why` is told what made s less than 1 (empty when s = 1), in the regulation's terms.
double s_factor(const fc::DamageResult& r, const std::vector<fc::Opening>& openings,
                const std::vector<std::size_t>& set, const std::vector<fc::Compartment>& cs,
                const SubdivisionData& d, double displacement_t, std::string& why) {
  why.clear();
  if (r.status != fc::DamageStatus::survives) {
    why = fc::to_string(r.status);
    return 0.0;
  }
  // Reg. 7-2.5.2.1: the final waterline immerses the lower edge of an opening through which progressive
  // flooding may take place — unprotected, or closed only weathertight (doors, hatch covers, air pipes,
  // ventilators) — that does not lead into the spaces already flooded.
  for (std::size_t k = 0; k < openings.size(); ++k)
    if (openings[k].kind != fc::OpeningKind::watertight && r.openings[k].immersed &&
        !(openings[k].leads_to >= 0 &&
          std::find(set.begin(), set.end(), static_cast<std::size_t>(openings[k].leads_to)) != set.end())) {
      why = "opening " + openings[k].name + " under the final waterline (7-2.5.2.1)";
      return 0.0;
    }
  // Reg. 7-2.5.2.2 and 7-2.5.3: a point that must stay dry under the final waterline.
  if (const ImmersionLimit* l = immersed_limit(d.immersion_limits, r.equilibrium.attitude, false)) {
    why = "immersion limit " + l->name + " under the final waterline (" +
          (l->stages == ImmersionStages::final_stage ? "7-2.5.2.2" : "7-2.5.3") + ")";
    return 0.0;
  }
  const bool roro = involves_roro_space(set, cs);
  const double theta_e = std::abs(r.equilibrium.attitude.heel_rad) * kDegPerRad;
  const double range = r.range_rad * kDegPerRad;
  double s = s_final(r.gz_max_m, range, theta_e, d.type, d.edition, roro);
  {
    const FinalTargets t = s_final_targets(d.type, d.edition, roro);
    const bool big = t.range_deg > 16.0;  // MSC.421(98)'s 0.20 m / 20°
    std::vector<std::string> parts;
    if (heel_factor_k(theta_e, d.type) < 1.0) parts.push_back("heel (K < 1)");
    if (r.gz_max_m < t.gz_max_m) parts.push_back(std::string("GZmax < ") + (big ? "0.20" : "0.12") + " m");
    if (range < t.range_deg) parts.push_back(std::string("range < ") + (big ? "20" : "16") + "°");
    for (const auto& p : parts) why += (why.empty() ? "" : ", ") + p;
  }
  if (d.type == ShipType::passenger) {
    const double mom = s_mom(r.gz_max_m, displacement_t, heeling_moment_tm(d));
    if (mom < 1.0) why += std::string(why.empty() ? "" : ", ") + "heeling moment (s_mom, 7-2.4)";
    s *= mom;  // Reg. 7-2.1: s = s_final · s_mom (s_int: flooding stages)
  }
  return s;
}

bool holds_liquid(const std::vector<std::size_t>& set, const std::vector<fc::Compartment>& cs,
                  const fc::LoadingCondition& lc) {
  return std::any_of(set.begin(), set.end(), [&](std::size_t i) { return fc::is_tank(cs, i, lc); });
}

// Final floods that several tasks of one index share. With its breached tanks kept (Reg. 7-3.1) a tank is
// taken as intact, so the body is the condition's with the set's other rooms open to the sea, whichever tanks
// the set held, and it is the body of a set without tanks flooded with the liquids lost: {AP, T1} with T1
// kept is {AP}'s calculation. On the Ro-Ro 9 195 of the 9 219 calculations hold liquid, and their kept floods
// are 4 479 bodies, 24 of them another calculation's lost one. flood() reads of its damage case, beyond the
// body, only which openings lead into a breached room (they do not end the range) and the rooms' names, and
// of its options the curve's stop, which follows the set's targets (so it is in the key): a shared result is
// the one each task would compute, bit for bit; the names are put back by the task. Only for the
// lost-buoyancy method: the added-weight iteration runs over every room of the set, tanks included.
// Each result is computed once, by the first task to need it; the others wait for it (a pure function of
// the key, so the index does not depend on which thread that is).
class SharedFloods {
 public:
  struct Key {
    int condition = 0;
    std::vector<std::size_t> open_rooms;           // the set's rooms open to the sea, in the set's order
    std::vector<bool> opening_breached;            // per opening of the ship: it leads into a room of the set
    double stop_range_deg = 0.0, stop_gz_m = 0.0;  // the curve's stop (a set's own targets, Reg. 7-2.3)
    auto operator<=>(const Key&) const = default;
  };

  // The key of `set` flooded in condition k, or nothing when its body is not the tanks-kept body (a tank in
  // the set whose liquid is lost).
  static std::optional<Key> key(int k, const std::vector<std::size_t>& set, const fc::Arrangement& ship,
                                const fc::LoadingCondition& lc, const fc::FloodingOptions& fo) {
    if (fo.method != fc::FloodingMethod::lost_buoyancy) return std::nullopt;
    Key key;
    key.condition = k;
    for (std::size_t i : set) {
      if (!fc::is_tank(ship.compartments, i, lc))
        key.open_rooms.push_back(i);
      else if (!fo.breached_tanks_keep_liquid)
        return std::nullopt;
    }
    for (const fc::Opening& o : ship.openings)
      key.opening_breached.push_back(
          o.leads_to >= 0 &&
          std::find(set.begin(), set.end(), static_cast<std::size_t>(o.leads_to)) != set.end());
    key.stop_range_deg = fo.stop_range_deg;
    key.stop_gz_m = fo.stop_gz_m;
    return key;
  }

  // The flood of `key`, computed by the first task to ask and shared, not copied, with the others.
  template <class Compute>
  std::shared_ptr<const fc::DamageResult> get(Key key, Compute compute) {
    std::promise<std::shared_ptr<const fc::DamageResult>> promise;
    std::shared_future<std::shared_ptr<const fc::DamageResult>> result;
    bool mine = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto [it, inserted] = slots_.try_emplace(std::move(key));
      if (inserted) {
        it->second = promise.get_future().share();
        mine = true;
      } else {
        ++shared_;
      }
      result = it->second;
    }
    if (mine) {
      try {
        promise.set_value(std::make_shared<const fc::DamageResult>(compute()));
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    return result.get();
  }

  int shared() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return shared_;
  }

 private:
  mutable std::mutex mutex_;
  std::map<Key, std::shared_future<std::shared_ptr<const fc::DamageResult>>> slots_;
  int shared_ = 0;
};

// flood() of `set`, through `shared` where its body is one several tasks may have. The result's compartment
// names are those of the task that computed it (the index reads only its figures and openings).
std::shared_ptr<const fc::DamageResult> flood_set(const fc::Arrangement& ship, const fc::LoadingCondition& lc,
                                                  int condition, const std::vector<std::size_t>& set,
                                                  const fc::FloodingOptions& fo, SharedFloods* shared) {
  const fc::DamageCase dc{"", set};
  const std::optional<SharedFloods::Key> key =
      shared ? SharedFloods::key(condition, set, ship, lc, fo) : std::nullopt;
  if (!key) return std::make_shared<const fc::DamageResult>(fc::flood(ship, lc, dc, fo));
  return shared->get(*key, [&] { return fc::flood(ship, lc, dc, fo); });
}

// One distinct flooding calculation of the index (Reg. 7-2): the set flooded from one initial condition,
// in time first where flood openings lead from it (Reg. 7-2.2, MSC.362(92)), then to its final equilibrium
// with the breached tanks' liquid lost and kept (Reg. 7-3.1), the worse s kept.
// `liquid_surfaces`: upright_liquid_surfaces() of `lc`, where every calculation's liquid levels start.
void evaluate_task(Task& task, const fc::Arrangement& ship, const fc::LoadingCondition& lc, int condition,
                   double displacement_t, const SubdivisionData& d, const IndexOptions& options,
                   bool intermediate_applies, const std::vector<Eigen::Vector3d>& liquid_surfaces,
                   SharedFloods* shared) {
  const std::vector<fc::Compartment>& cs = ship.compartments;
  const std::vector<fc::Opening>& openings = ship.openings;
  fc::FloodingOptions fo;
  fo.liquid_surface_hints = &liquid_surfaces;
  fo.draught = task.draught;
  fo.gz_step_deg = options.gz_step_deg;
  fo.gz_extent_deg = options.gz_extent_deg;
  fo.screen_gz_points = options.screen_gz_points;
  // Flooding in time through the flood openings the set leads to (Reg. 7-2.2, MSC.362(92)): the rooms
  // that end with water join the final set; the stages give s_intermediate where the rule applies.
  std::vector<std::size_t> final_set = task.set;
  double s_int = 1.0;
  // Reg. 7-2.5.3: an every-stage immersion limit under an intermediate stage's waterline.
  std::string stage_limit;
  if (!d.flood_openings.empty()) {
    const fc::DamageCase dc{"", task.set};
    const fc::FloodingNetwork net = fc::damage_network(cs, dc, d.flood_openings);
    if (!net.rooms.empty()) {
      fc::ProgressiveFloodingOptions po;
      po.duration_s = options.flooding_time_s;
      po.dt_s = options.flooding_dt_s;
      po.flooding = fo;
      po.flooding.stop_range_deg = 7.0;  // s_intermediate caps range at 7° and GZmax at 0.05 m
      po.flooding.stop_gz_m = 0.05;
      const fc::ProgressiveFlooding run = fc::flood_progressive(ship, lc, dc, net, po);
      if (intermediate_applies) s_int = assess_intermediate_stages(run, d.type).s_intermediate;
      for (std::size_t k = 0; k + 1 < run.stages.size() && stage_limit.empty(); ++k) {
        const fc::DamageResult& sr = run.stages[k].result;
        if (!fc::has_floating_position(sr)) continue;
        if (const ImmersionLimit* l = immersed_limit(d.immersion_limits, sr.equilibrium.attitude, true))
          stage_limit = "immersion limit " + l->name + " under the waterline of stage '" +
                        run.stages[k].label + "' (7-2.5.3)";
      }
      task.equalisation_time_s = run.equalisation_time_s;
      if (!run.stages.empty() && run.status == fc::ProgressiveStatus::settled)
        for (std::size_t i = 0; i < net.rooms.size(); ++i)
          if (run.stages.back().water_m3[i] > 1e-6 * cs[net.rooms[i]].volume_m3)
            final_set.push_back(net.rooms[i]);
      std::sort(final_set.begin(), final_set.end());
    }
  }
  task.s_intermediate = s_int;
  task.final_set = final_set;
  // s cannot change once GZ has stayed positive over the Range target and reached the GZmax target (Reg.
  // 7-2.3 caps both at them) and, on a passenger ship, the GZmax from which s_mom is 1 (Reg. 7-2.4.1.2 caps
  // it there): the rest of the curve could only raise GZmax and the range, which s no longer reads.
  if (options.stop_gz_curves_at_targets) {
    const FinalTargets t = s_final_targets(d.type, d.edition, involves_roro_space(final_set, cs));
    fo.stop_range_deg = t.range_deg;
    fo.stop_gz_m = t.gz_max_m;
    if (d.type == ShipType::passenger)
      fo.stop_gz_m = std::max(fo.stop_gz_m, s_mom_capping_gz_m(displacement_t, heeling_moment_tm(d)));
  }
  std::shared_ptr<const fc::DamageResult> r = flood_set(ship, lc, condition, final_set, fo, shared);
  std::string why;
  double s = s_factor(*r, openings, final_set, cs, d, displacement_t, why);
  // Reg. 7-3.1: liquids at 0 or 0.95, whichever is more severe: also the tanks taken intact.
  if (holds_liquid(task.set, cs, lc)) {
    fo.breached_tanks_keep_liquid = true;
    std::shared_ptr<const fc::DamageResult> kept = flood_set(ship, lc, condition, final_set, fo, shared);
    std::string why_kept;
    const double s_kept = s_factor(*kept, openings, final_set, cs, d, displacement_t, why_kept);
    if (s_kept < s) {
      s = s_kept;
      r = std::move(kept);
      why = why_kept + (why_kept.empty() ? "" : ", ") + "tanks intact (7-3.1)";
    }
  }
  if (s_int < s) why += std::string(why.empty() ? "" : ", ") + "intermediate stage (7-2.2)";
  task.s = std::min(s, s_int);  // Reg. 7-2.1: s = min(s_intermediate, s_final · s_mom)
  if (!stage_limit.empty()) {
    task.s = 0.0;
    why += (why.empty() ? "" : ", ") + stage_limit;
  }
  task.s_reason = why;
  task.governing = {r->status,        r->equilibrium.attitude.heel_rad,
                    r->gz_max_m,      r->range_rad,
                    r->stopped_early, r->deck_edge.least_m};
}

}  // namespace

const char* to_string(IndexStatus s) {
  return s == IndexStatus::computed ? "computed" : "no_initial_condition";
}

std::vector<std::string> check_initial_draughts(const double draft_m[3], const std::string loadcase[3]) {
  const char* label[3] = {"ds", "dp", "dl"};
  auto show = [&](int k) {
    std::ostringstream o;
    o.precision(4);
    o << std::fixed << label[k] << " = " << draft_m[k] << " m (load case '" << loadcase[k] << "')";
    return o.str();
  };
  constexpr double kOrderTolerance_m = 1e-3;
  if (draft_m[2] > draft_m[1] + kOrderTolerance_m || draft_m[1] > draft_m[0] + kOrderTolerance_m)
    throw InputError("subdivision.initial_conditions",
                     "the initial conditions are out of order: " + show(0) + ", " + show(1) + ", " + show(2) +
                         "; SOLAS II-1/2.10-2.12 needs dl <= dp <= ds",
                     "name the deepest condition ds, the light service condition dl and the partial one dp");
  // Reg. 2.11: the partial subdivision draught is dl plus 60 % of ds − dl.
  const double dp_rule = draft_m[2] + 0.6 * (draft_m[0] - draft_m[2]);
  const double tolerance = std::max(0.05, 0.02 * (draft_m[0] - draft_m[2]));
  std::vector<std::string> w;
  if (std::abs(draft_m[1] - dp_rule) > tolerance) {
    std::ostringstream o;
    o.precision(4);
    o << std::fixed << "subdivision.initial_conditions: " << show(1)
      << " is not the partial subdivision draught "
      << "of SOLAS II-1/2.11, dl + 0.6 (ds - dl) = " << dp_rule << " m (" << show(0) << ", " << show(2)
      << "): off by " << draft_m[1] - dp_rule << " m, more than " << tolerance << " m";
    w.push_back(o.str());
  }
  return w;
}

double draught_at_mid_ls_m(const hull::Equilibrium& e, const hull::HullParticulars& hp,
                           const SubdivisionData& d) {
  const double x_mid = d.zones_x_m.front() + 0.5 * d.ls_m;
  return e.waterplane.draft_m + e.waterplane.trim_m / hp.length_m * (hp.x_reference_m - x_mid);
}

IndexResult attained_subdivision_index(const fc::Arrangement& ship, const InitialConditions& ic,
                                       const SubdivisionData& d, const IndexOptions& options) {
  const hull::Hull& hull = ship.hull;
  const std::vector<fc::Compartment>& cs = ship.compartments;
  const hull::Environment& env = ship.environment;
  d.validate();
  options.validate();
  if (!ic.ds || !ic.dp || !ic.dl)
    throw InputError("subdivision.initial_conditions", "needs ds, dp and dl", "name a load case for each");
  IndexResult result;
  result.required_index = required_index(d);
  const fc::LoadingCondition* lcs[3] = {ic.ds, ic.dp, ic.dl};
  const fc::Draught which[3] = {fc::Draught::ds, fc::Draught::dp, fc::Draught::dl};
  double draft[3], displacement[3];
  hull::Attitude intact[3];
  for (int k = 0; k < 3; ++k) {
    const hull::FloatingBody body = fc::intact_body(hull, cs, *lcs[k]);
    const hull::Equilibrium e = hull::solve_equilibrium(body, env);
    if (e.status != hull::EquilibriumStatus::converged) {
      // A physical outcome, not bad input: the condition sinks (or floats nowhere), so there is no index.
      result.status = IndexStatus::no_initial_condition;
      result.message = std::string("the ") +
                       (k == 0   ? "ds"
                        : k == 1 ? "dp"
                                 : "dl") +
                       " initial condition (load case '" + lcs[k]->name + "') " +
                       (e.status == hull::EquilibriumStatus::sinks ? "sinks" : "has no equilibrium") + ": " +
                       e.message;
      result.reason = result.message;
      return result;
    }
    draft[k] = draught_at_mid_ls_m(e, hull.particulars(), d);
    displacement[k] = e.displacement_t;
    intact[k] = e.attitude;
    result.partial[k] = {which[k], lcs[k]->name, draft[k], 0.0,
                         partial_index_floor(d.type) * result.required_index};
  }
  {
    const std::string names[3] = {lcs[0]->name, lcs[1]->name, lcs[2]->name};
    result.warnings = check_initial_draughts(draft, names);
  }
  // Without openings that can flood (Reg. 7-2.5.2.1) or end the range (7-2.3) nothing reduces s for them:
  // on the 140 m trial ship six vents took A from 0.968 to 0.922.
  if (std::none_of(ship.openings.begin(), ship.openings.end(),
                   [](const fc::Opening& o) { return o.kind != fc::OpeningKind::watertight; }))
    result.warnings.push_back(
        "openings: no unprotected or weathertight openings are given, so no s is reduced by an opening "
        "under the waterline (SOLAS II-1/7-2.5.2.1) or ending the range (7-2.3): the index is optimistic if "
        "the ship has vents, air pipes, doors or hatches");
  // An immersion limit under an intact waterline already makes every case of that condition s = 0: most
  // likely a point given in the wrong axes (y positive to port, z from the keel) or units.
  for (int k = 0; k < 3; ++k)
    if (const ImmersionLimit* l = immersed_limit(d.immersion_limits, intact[k], false))
      result.warnings.push_back(
          "subdivision.immersion_limits: '" + l->name + "' is under the intact waterline of " +
          std::string(k == 0   ? "ds"
                      : k == 1 ? "dp"
                               : "dl") +
          " (load case '" + lcs[k]->name + "'), so every case of that condition has s = 0: check its points");
  std::vector<fc::Placement> placements;
  for (const auto& c : cs) placements.push_back(fc::place(c, hull, d.zones_x_m, draft[0]));
  // One side stands for both only where nothing of the ship or its loading tells them apart (Reg. 7.5).
  const std::string asymmetric = index_asymmetry(ship, ic, d);
  const bool symmetric = asymmetric.empty();
  if (!symmetric && arrangement_is_symmetric(cs, d.breadth_m))
    result.warnings.push_back(both_sides_warning(asymmetric));
  result.cases = generate_cases(cs, placements, d, symmetric);

  // Vertical levels of each case and the flooding sets they need (Reg. 7-2.6), shared between cases.
  std::map<std::pair<int, std::vector<std::size_t>>, std::size_t> task_index;
  std::vector<Task> tasks;
  struct LevelPlan {
    double h, v;
    std::vector<std::size_t> sets;  // task indices whose minimum is s_min
  };
  std::vector<std::vector<LevelPlan>> plans;  // draught-major, per case
  auto task_for = [&](int k, std::vector<std::size_t> set) {
    auto key = std::make_pair(k, set);
    auto it = task_index.find(key);
    if (it != task_index.end()) return it->second;
    tasks.push_back({which[k], std::move(set), 0.0, {}, 1.0, std::nullopt, {}, {}});
    task_index.emplace(std::move(key), tasks.size() - 1);
    return tasks.size() - 1;
  };
  for (int k = 0; k < 3; ++k)
    for (const GeneratedCase& g : result.cases) {
      // Horizontal boundaries: the tops of the case's compartments below the highest one.
      std::vector<double> tops;
      double highest = -std::numeric_limits<double>::infinity();
      for (std::size_t i : g.compartments) highest = std::max(highest, cs[i].bounds.z_m[1]);
      for (std::size_t i : g.compartments)
        if (cs[i].bounds.z_m[1] < highest - 1e-9) tops.push_back(cs[i].bounds.z_m[1]);
      std::sort(tops.begin(), tops.end());
      tops.erase(std::unique(tops.begin(), tops.end(), [](double a, double b) { return b - a <= 1e-9; }),
                 tops.end());
      auto set_below = [&](double h) {
        std::vector<std::size_t> s;
        for (std::size_t i : g.compartments)
          if (cs[i].bounds.z_m[0] < h - 1e-9) s.push_back(i);
        return s;
      };
      std::vector<LevelPlan> levels;
      std::vector<std::size_t> lesser;  // sets of all lower boundaries (lesser extents)
      for (double h : tops) {
        const auto s = set_below(h);
        if (!s.empty()) lesser.push_back(task_for(k, s));
        if (h > draft[k]) levels.push_back({h, v_factor(h, draft[k]), lesser});
      }
      lesser.push_back(task_for(k, g.compartments));
      levels.push_back({highest, 1.0, lesser});
      plans.push_back(std::move(levels));
    }

  // Run every distinct flooding calculation, in parallel; each result goes to its own slot.
  // Reg. 7-2.2: s_intermediate for passenger ships, and (SOLAS 2020) for cargo ships fitted with
  // cross-flooding devices.
  const bool cross_flooding_devices =
      std::any_of(d.flood_openings.begin(), d.flood_openings.end(),
                  [](const auto& o) { return o.kind == fc::FloodOpeningKind::cross_flooding; });
  const bool intermediate_applies =
      d.type == ShipType::passenger || (d.edition == Edition::solas2020 && cross_flooding_devices);
  // With a cache: the fingerprint of each calculation's inputs (see FloodingCache), from a context common
  // to all, one per initial condition and the flooded rooms'.
  std::vector<CacheKey> keys;
  if (options.cache) {
    Fingerprint context;
    context.number(env.water_density_t_per_m3);
    context.number(env.gravity_m_per_s2);
    for (double v :
         {options.gz_step_deg, options.gz_extent_deg, options.flooding_time_s, options.flooding_dt_s,
          d.breadth_m, d.lateral_area_m2, d.lateral_area_lever_m, d.survival_craft_moment_tm})
      context.number(v);
    context.word(static_cast<std::uint64_t>(d.type));
    context.word(static_cast<std::uint64_t>(d.edition));
    context.word(d.passengers ? static_cast<std::uint64_t>(*d.passengers) + 1 : 0);
    context.word(intermediate_applies ? 1 : 0);
    context.word(options.screen_gz_points ? 1 : 0);
    context.word(options.stop_gz_curves_at_targets ? 1 : 0);
    context.combine(geometry_fingerprint(hull));
    context.word(ship.openings.size());
    for (const fc::Opening& o : ship.openings) {
      context.text(o.name);
      add_vector(context, o.position_m);
      context.word(static_cast<std::uint64_t>(o.kind));
      context.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(o.leads_to)));
    }
    std::vector<Fingerprint> room(cs.size());
    for (std::size_t i = 0; i < cs.size(); ++i) room[i] = compartment_fingerprint(cs[i]);
    context.word(d.immersion_limits.size());
    for (const ImmersionLimit& l : d.immersion_limits) {
      context.text(l.name);
      context.word(static_cast<std::uint64_t>(l.stages));
      context.word(l.points_m.size());
      for (const Eigen::Vector3d& p : l.points_m) add_vector(context, p);
    }
    context.word(d.flood_openings.size());
    for (const fc::FloodOpening& o : d.flood_openings) {
      context.text(o.name);
      context.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(o.from)));
      context.word(static_cast<std::uint64_t>(static_cast<std::int64_t>(o.to)));
      for (double v :
           {o.area_m2, o.discharge_coefficient, o.z_bottom_m, o.z_top_m, o.x_m, o.y_m, o.collapse_head_m})
        context.number(v);
      context.word(static_cast<std::uint64_t>(o.kind));
    }
    if (!d.flood_openings.empty())  // flooding in time may reach any room
      for (const Fingerprint& f : room) context.combine(f);
    Fingerprint condition[3];
    for (int k = 0; k < 3; ++k) {
      Fingerprint& f = condition[k];
      f.combine(context);
      f.word(static_cast<std::uint64_t>(k));
      f.number(displacement[k]);
      f.word(lcs[k]->items.size());
      for (const fc::MassItem& m : lcs[k]->items) {
        f.number(m.mass_t);
        add_vector(f, m.centre_m);
      }
      // An empty tank changes nothing of a calculation (stage_body and holds_liquid skip it): its geometry
      // stays out of the fingerprint, so moving its boundary does not invalidate the condition's work.
      for (const fc::TankFill& t : lcs[k]->tanks) {
        if (!(t.volume_m3 > 0)) continue;
        f.word(t.tank);
        f.number(t.volume_m3);
        f.number(t.density_t_per_m3);
        f.combine(room.at(t.tank));
      }
    }
    keys.reserve(tasks.size());
    for (const Task& t : tasks) {
      Fingerprint f = condition[draught_index(t.draught)];
      f.word(t.set.size());
      for (std::size_t i : t.set) {
        f.word(i);
        f.combine(room[i]);
      }
      keys.push_back(f.value());
    }
  }
  // Each condition's tanks level the same way upright in every damage case, where the damaged equilibria
  // start: levelled once here, a start for all of them (a function of the tanks alone, so cached and fresh
  // calculations start alike).
  std::vector<Eigen::Vector3d> liquid_surfaces[3];
  for (int k = 0; k < 3; ++k) liquid_surfaces[k] = fc::upright_liquid_surfaces(cs, *lcs[k]);
  std::vector<char> reused(tasks.size(), 0);
  SharedFloods shared;
  auto work = [&](std::size_t t) {
    if (options.cache) {
      if (const std::shared_ptr<const Task> stored = options.cache->impl().find(keys[t])) {
        tasks[t] = *stored;
        reused[t] = 1;
        return;
      }
    }
    const int k = draught_index(tasks[t].draught);
    evaluate_task(tasks[t], ship, *lcs[k], k, displacement[k], d, options, intermediate_applies,
                  liquid_surfaces[k], options.share_calculations ? &shared : nullptr);
    if (options.cache) options.cache->impl().store(keys[t], tasks[t]);
  };
  parallel_for(tasks.size(), options.threads, work, options.progress, "flooding calculations");
  result.evaluations = static_cast<int>(tasks.size());
  result.evaluations_reused = static_cast<int>(std::count(reused.begin(), reused.end(), 1));
  result.floods_shared = shared.shared();

  // Sums in case order (deterministic for any thread count).
  double partial_side[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  std::size_t plan = 0;
  for (int k = 0; k < 3; ++k)
    for (std::size_t ci = 0; ci < result.cases.size(); ++ci, ++plan) {
      const GeneratedCase& g = result.cases[ci];
      CaseResult cr;
      cr.case_index = ci;
      cr.draught = which[k];
      double v_prev = 0.0, s_sum = 0.0;
      for (const LevelPlan& lp : plans[plan]) {
        LevelResult lr;
        lr.h_m = lp.h;
        lr.v = lp.v;
        lr.s_min = std::numeric_limits<double>::infinity();
        // The governing set has the least s; where several share it (often all at s = 1) the largest
        // extent governs, the last in lp.sets: the case's own compartments over a lesser extent.
        std::size_t governing = lp.sets.front();
        for (std::size_t t : lp.sets)
          if (tasks[t].s <= lr.s_min) {
            lr.s_min = tasks[t].s;
            governing = t;
          }
        lr.governing = tasks[governing].set;
        s_sum += (lr.v - v_prev) * lr.s_min;
        v_prev = lr.v;
        if (cr.levels.empty()) {
          const Task::Figures& r = tasks[governing].governing;
          cr.status = r.status;
          cr.theta_e_deg = std::abs(r.theta_e_rad) * kDegPerRad;
          cr.gz_max_m = r.gz_max_m;
          cr.range_deg = r.range_rad * kDegPerRad;
          cr.gz_stopped_at_targets = r.gz_stopped_at_targets;
          cr.deck_freeboard_m = r.deck_freeboard_m;
          cr.s_intermediate = tasks[governing].s_intermediate;
          cr.equalisation_time_s = tasks[governing].equalisation_time_s;
          cr.final_set = tasks[governing].final_set;
        }
        lr.s_reason = tasks[governing].s_reason;
        cr.levels.push_back(std::move(lr));
      }
      cr.v = cr.levels.front().v;
      cr.s = s_sum;
      const double weight = (g.side == DamageSide::both || d.sides == SideCombination::worse) ? 1.0 : 0.5;
      cr.contribution = weight * g.p * s_sum;
      partial_side[k][g.side == DamageSide::port ? 1 : 0] += g.p * s_sum;
      result.results.push_back(std::move(cr));
    }
  for (int k = 0; k < 3; ++k) {
    double a;
    if (symmetric)
      a = partial_side[k][0];
    else if (d.sides == SideCombination::mean)
      a = 0.5 * (partial_side[k][0] + partial_side[k][1]);
    else
      a = std::min(partial_side[k][0], partial_side[k][1]);
    result.partial[k].index = a;
  }
  result.attained_index =
      attained_index(result.partial[0].index, result.partial[1].index, result.partial[2].index);
  result.passes = result.attained_index >= result.required_index;
  if (!result.passes)
    result.reason = "A = " + std::to_string(result.attained_index) +
                    " is below R = " + std::to_string(result.required_index);
  for (const auto& p : result.partial)
    if (p.index < p.floor) {
      result.passes = false;
      result.reason += std::string(result.reason.empty() ? "" : "; ") + "partial index at " +
                       (p.draught == fc::Draught::ds   ? "ds"
                        : p.draught == fc::Draught::dp ? "dp"
                                                       : "dl") +
                       " = " + std::to_string(p.index) + " is below " + std::to_string(p.floor);
    }
  return result;
}

}  // namespace floodline::regulations
