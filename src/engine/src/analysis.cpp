#include "floodline/engine/analysis.hpp"

#include <algorithm>

#include <cmath>
#include <limits>

#include "floodline/base/error.hpp"
#include "floodline/base/interpolation.hpp"
#include "floodline/base/parallel.hpp"

namespace floodline::engine {

std::vector<hull::Hydrostatics> hydrostatic_table(const Ship& ship, const std::vector<double>& drafts_m,
                                                  double heel_deg, double trim_m) {
  std::vector<hull::Hydrostatics> out;
  out.reserve(drafts_m.size());
  for (double t : drafts_m)
    out.push_back(hull::hydrostatics(ship.hull, {t, heel_deg * kRadPerDeg, trim_m}, ship.environment));
  return out;
}

IntactStability intact_stability(const Ship& ship, const LoadCase& lc, const std::vector<double>& heels_deg) {
  IntactStability r;
  r.loadcase = lc.name;
  const hull::FloatingBody body = compartments::intact_body(ship.hull, ship.compartments, lc.condition);
  r.equilibrium = hull::solve_equilibrium(body, ship.environment);
  std::vector<double> heels;
  heels.reserve(heels_deg.size());
  for (double h : heels_deg) heels.push_back(h * kRadPerDeg);
  const double from =
      r.equilibrium.status == hull::EquilibriumStatus::converged ? r.equilibrium.attitude.heel_rad : 0.0;
  if (r.equilibrium.status == hull::EquilibriumStatus::sinks) {
    r.gz.status = hull::EquilibriumStatus::sinks;
    r.gz.message = r.equilibrium.message;
    return r;
  }
  r.gz = hull::gz_curve(body, heels, ship.environment, {}, from);
  const bool starboard = std::any_of(heels.begin(), heels.end(), [&](double h) { return h > from + 1e-9; });
  const bool port = std::any_of(heels.begin(), heels.end(), [&](double h) { return h < from - 1e-9; });
  if (starboard || !port) r.sides.push_back(hull::summarize_gz(r.gz.points, from, 1));
  if (port) r.sides.push_back(hull::summarize_gz(r.gz.points, from, -1));
  return r;
}

compartments::LoadingSummary loading_summary(const Ship& ship, const LoadCase& lc) {
  return compartments::summarize_loading(ship.hull, ship.compartments, lc.condition, ship.environment);
}

void require_intact_equilibrium(const hull::Equilibrium& e, const std::string& loadcase) {
  if (e.status != hull::EquilibriumStatus::converged)
    throw InputError("load case '" + loadcase + "'",
                     std::string("no intact equilibrium (") + hull::to_string(e.status) + ")",
                     "check the load case");
}

compartments::DamageResult damage_stability(const Ship& ship, const LoadCase& lc,
                                            const compartments::DamageCase& dc,
                                            const compartments::FloodingOptions& options) {
  return compartments::flood(ship.arrangement(), lc.condition, dc, options);
}

compartments::ProgressiveFlooding progressive_flooding(
    const Ship& ship, const LoadCase& lc, const compartments::DamageCase& dc,
    const compartments::ProgressiveFloodingOptions& options, const compartments::Breach& breach) {
  const compartments::FloodingNetwork net = compartments::damage_network(
      ship.compartments, dc, ship.flood_openings, breach, ship.unvented_compartments);
  return compartments::flood_progressive(ship.arrangement(), lc.condition, dc, net, options);
}

FloodStudy flood_study(const Ship& ship, const LoadCase& lc, const compartments::DamageCase& dc,
                       const compartments::ProgressiveFloodingOptions& options,
                       const compartments::Breach& breach) {
  FloodStudy f;
  f.run = progressive_flooding(ship, lc, dc, options, breach);
  f.assessment = regulations::assess_intermediate_stages(
      f.run, required_type(ship.info, "the intermediate stages of flooding (SOLAS II-1/7-2.2)"));
  for (std::size_t k = 0; k < f.run.stages.size(); ++k) {
    const auto& r = f.run.stages[k].result;
    const bool final_stage = k + 1 == f.run.stages.size();
    f.stage_s_intermediate.push_back(
        !final_stage && r.status == compartments::DamageStatus::survives
            ? regulations::s_intermediate(r.gz_max_m, r.range_rad * kDegPerRad,
                                          std::abs(r.equilibrium.attitude.heel_rad) * kDegPerRad,
                                          *ship.info.type)
            : std::numeric_limits<double>::quiet_NaN());
  }
  return f;
}

std::vector<std::string> immersion_limits_under(const Ship& ship,
                                                const compartments::ProgressiveFlooding& run, std::size_t k) {
  std::vector<std::string> names;
  const compartments::DamageResult& r = run.stages.at(k).result;
  if (!ship.subdivision || !compartments::has_floating_position(r)) return names;
  const bool final_stage = k + 1 == run.stages.size();
  for (const regulations::ImmersionLimit& l : ship.subdivision->data.immersion_limits)
    if ((final_stage || l.stages == regulations::ImmersionStages::every_stage) &&
        regulations::is_immersed(l, r.equilibrium.attitude))
      names.push_back(l.name);
  return names;
}

const char* to_string(DamagedGm g) {
  switch (g) {
    case DamagedGm::lost_buoyancy:
      return "lost_buoyancy";
    case DamagedGm::intact_displacement:
      return "intact_displacement";
    case DamagedGm::added_weight:
      return "added_weight";
  }
  return "?";
}

DamagedGm parse_damaged_gm(const std::string& text, const std::string& where) {
  for (DamagedGm g : {DamagedGm::lost_buoyancy, DamagedGm::intact_displacement, DamagedGm::added_weight})
    if (text == to_string(g)) return g;
  throw InputError(where, "unknown GM '" + text + "'",
                   "use lost_buoyancy, intact_displacement or added_weight");
}

double damaged_gm(const compartments::DamageResult& r, DamagedGm which) {
  switch (which) {
    case DamagedGm::lost_buoyancy:
      return r.equilibrium.gm_m;
    case DamagedGm::intact_displacement:
      return r.gm_intact_displacement_m;
    case DamagedGm::added_weight:
      return r.gm_added_weight_m;
  }
  return r.equilibrium.gm_m;
}

compartments::FloodingOptions gm_only_flooding_options() {
  compartments::FloodingOptions o;
  o.gz_step_deg = 1.0;
  o.gz_extent_deg = 1.0;
  return o;
}

dynamics::GmTable damage_gm_table(const Ship& ship, DamagedGm which,
                                  const std::vector<std::string>& loadcases) {
  std::vector<const LoadCase*> lcs;
  if (loadcases.empty())
    for (const auto& lc : ship.loadcases) lcs.push_back(&lc);
  else
    for (const auto& n : loadcases) lcs.push_back(&ship.loadcase(n));
  dynamics::GmTable t;
  const std::size_t nl = lcs.size(), nd = ship.damage_cases.size();
  std::vector<double> cells((nd + 1) * nl, std::numeric_limits<double>::quiet_NaN());
  const compartments::FloodingOptions o = gm_only_flooding_options();
  auto cell = [&](std::size_t k) {
    {
      const std::size_t row = k / nl, col = k % nl;
      if (row == 0) {
        const hull::Equilibrium e = loading_summary(ship, *lcs[col]).equilibrium;
        if (e.status == hull::EquilibriumStatus::converged) cells[k] = e.gm_m;
      } else {
        const auto r = damage_stability(ship, *lcs[col], ship.damage_cases[row - 1], o);
        if (r.status != compartments::DamageStatus::sinks &&
            r.status != compartments::DamageStatus::no_equilibrium)
          cells[k] = damaged_gm(r, which);
      }
    }
  };
  parallel_for(cells.size(), 0, cell);
  for (const LoadCase* lc : lcs) t.loadcases.push_back(lc->name);
  t.intact_gm_m.assign(cells.begin(), cells.begin() + static_cast<std::ptrdiff_t>(nl));
  for (std::size_t d = 0; d < nd; ++d) {
    dynamics::GmTable::Row row;
    row.damage_case = ship.damage_cases[d].name;
    for (std::size_t c : ship.damage_cases[d].compartments)
      row.compartment += (row.compartment.empty() ? "" : "+") + ship.compartments[c].name;
    row.gm_m.assign(cells.begin() + static_cast<std::ptrdiff_t>((d + 1) * nl),
                    cells.begin() + static_cast<std::ptrdiff_t>((d + 2) * nl));
    t.rows.push_back(row);
  }
  return t;
}

regulations::SubdivisionData subdivision_data(const Ship& ship, std::optional<regulations::Edition> edition) {
  if (!ship.subdivision)
    throw InputError(ship.source_path, "the ship file has no `subdivision` section",
                     "add subdivision.zones_x_m and subdivision.initial_conditions (docs/ship-file.md)");
  regulations::SubdivisionData d = ship.subdivision->data;
  if (edition) d.edition = *edition;
  d.flood_openings = ship.flood_openings;
  d.validate();
  return d;
}

std::vector<regulations::GeneratedCase> generated_cases(const Ship& ship,
                                                        std::vector<std::string>* warnings) {
  const regulations::SubdivisionData d = subdivision_data(ship);
  const LoadCase& ds = ship.loadcase(ship.subdivision->ds);
  const hull::Equilibrium e = hull::solve_equilibrium(
      compartments::intact_body(ship.hull, ship.compartments, ds.condition), ship.environment);
  if (e.status != hull::EquilibriumStatus::converged)
    throw InputError("subdivision.initial_conditions.ds",
                     "load case '" + ds.name + "' does not float: " + e.message, "check the load case");
  const double ds_draft = regulations::draught_at_mid_ls_m(e, ship.hull.particulars(), d);
  std::vector<compartments::Placement> placements;
  for (const auto& c : ship.compartments)
    placements.push_back(compartments::place(c, ship.hull, d.zones_x_m, ds_draft));
  const regulations::InitialConditions ic{&ds.condition, &ship.loadcase(ship.subdivision->dp).condition,
                                          &ship.loadcase(ship.subdivision->dl).condition};
  const std::string asymmetric = regulations::index_asymmetry(ship.arrangement(), ic, d);
  if (warnings && !asymmetric.empty() &&
      regulations::arrangement_is_symmetric(ship.compartments, d.breadth_m))
    warnings->push_back(regulations::both_sides_warning(asymmetric));
  return regulations::generate_cases(ship.compartments, placements, d, asymmetric.empty());
}

regulations::IndexResult subdivision_index(const Ship& ship, std::optional<regulations::Edition> edition,
                                           const regulations::IndexOptions& options) {
  const regulations::SubdivisionData d = subdivision_data(ship, edition);
  const regulations::InitialConditions ic{&ship.loadcase(ship.subdivision->ds).condition,
                                          &ship.loadcase(ship.subdivision->dp).condition,
                                          &ship.loadcase(ship.subdivision->dl).condition};
  return regulations::attained_subdivision_index(ship.arrangement(), ic, d, options);
}

double natural_roll_frequency(const Ship& ship, const LoadCase& lc) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  try {
    const ShipRoll r = ship_roll(ship, lc, nullptr);
    return r.status == RollStatus::ok ? r.omega_m_rad_s : kNaN;
  } catch (const InputError&) {
    return kNaN;  // no intact equilibrium
  }
}

const compartments::DamageCase* largest_gm_change_case(const Ship& ship, const LoadCase& lc,
                                                       DamagedGm which) {
  const compartments::FloodingOptions fo = gm_only_flooding_options();
  const double gi = loading_summary(ship, lc).equilibrium.gm_m;
  const compartments::DamageCase* worst = nullptr;
  double worst_change = -1.0;
  for (const auto& dc : ship.damage_cases) {
    const auto r = damage_stability(ship, lc, dc, fo);
    if (r.status != compartments::DamageStatus::survives) continue;
    const double change = std::abs(damaged_gm(r, which) - gi);
    if (change > worst_change) {
      worst_change = change;
      worst = &dc;
    }
  }
  return worst;
}

MathieuStudy mathieu_study(const Ship& ship, const LoadCase& lc, const compartments::DamageCase* damage,
                           double omega_rad_s) {
  MathieuStudy m;
  const auto intact = loading_summary(ship, lc);
  m.gm_m = intact.equilibrium.gm_m;
  if (damage) m.gm_amplitude_m = damage_stability(ship, lc, *damage).equilibrium.gm_m - m.gm_m;
  // Inertia of the intact condition (GM_m is its GM); damping of the condition that rolls: the damaged one
  // (its draft, trim and KG) when a damage case is given.
  const ShipRoll intact_roll = ship_roll(ship, lc, nullptr);
  if (intact_roll.status != RollStatus::ok)
    throw InputError("load case '" + lc.name + "'", "the intact condition has no positive GM",
                     "the Mathieu equation needs a natural roll frequency");
  dynamics::RollProperties rp = intact_roll.properties;
  if (damage) {
    const ShipRoll d = ship_roll(ship, lc, damage);
    if (d.status == RollStatus::ok && !ship.roll.value_or(dynamics::RollProperties{}).damping_given()) {
      rp.zeta.reset();
      rp.damping_t_m2_per_s = {{intact_roll.omega_m_rad_s}, {d.b44_t_m2_per_s}};
    }
    m.damaged_roll = d;
  }
  const bool damaged_damping =
      m.damaged_roll && m.damaged_roll->status == RollStatus::ok && m.damaged_roll->ikeda;
  const ShipRoll& used = damaged_damping ? *m.damaged_roll : intact_roll;
  m.zeta = used.zeta;
  m.b44_t_m2_per_s = used.b44_t_m2_per_s;
  m.damping_source = used.damping_source + (damaged_damping ? " (damaged condition)" : "");
  m.roll = intact_roll;
  m.mathieu = dynamics::mathieu_from_ship(intact.displacement_t, m.gm_m, m.gm_amplitude_m, rp, omega_rad_s,
                                          ship.environment.gravity_m_per_s2);
  m.floquet = dynamics::floquet(m.mathieu.params);
  return m;
}

ShipRollModel roll_model_from_ship(const Ship& ship, const LoadCase& lc,
                                   const compartments::DamageCase* damage, double omega) {
  if (!(omega > 0)) throw InputError("excitation frequency", "must be positive", "give ω > 0");
  // GZ from the equilibrium in the direction of the heel, to 180° at 1°.
  std::vector<double> psi, lever;
  double displacement = 0.0, gm = 0.0;
  if (damage) {
    compartments::FloodingOptions o;
    o.gz_extent_deg = 180.0;
    const compartments::DamageResult r = damage_stability(ship, lc, *damage, o);
    if (r.status != compartments::DamageStatus::survives)
      throw InputError("damage case '" + damage->name + "'",
                       std::string("the flooded ship ") + compartments::to_string(r.status) +
                           ": there is no restoring curve to fit",
                       "choose a damage case the ship survives");
    for (const auto& p : r.gz) {
      psi.push_back(r.heel_direction * (p.heel_rad - r.equilibrium.attitude.heel_rad));
      lever.push_back(r.heel_direction * p.gz_m);
    }
    displacement = r.equilibrium.displacement_t;
    gm = r.equilibrium.gm_m;
  } else {
    std::vector<double> heels;
    for (int k = 0; k <= 180; ++k) heels.push_back(k);
    const IntactStability s = intact_stability(ship, lc, heels);
    if (s.equilibrium.status != hull::EquilibriumStatus::converged || s.equilibrium.gm_m <= 0)
      throw InputError("load case '" + lc.name + "'", "the intact condition has no positive GM to fit",
                       "check the load case");
    for (const auto& p : s.gz.points) {
      psi.push_back(p.heel_rad);
      lever.push_back(p.gz_m);
    }
    displacement = s.equilibrium.displacement_t;
    gm = s.equilibrium.gm_m;
  }
  // The vanishing angle: GZ first turns negative (linear interpolation); the fit uses the points before it.
  double vanishing = psi.back();
  std::size_t n = psi.size();
  for (std::size_t k = 1; k < psi.size(); ++k)
    if (lever[k] < 0.0 && lever[k - 1] >= 0.0) {
      vanishing = zero_crossing(psi[k - 1], lever[k - 1], psi[k], lever[k]);
      n = k;
      break;
    }
  psi.resize(n);
  lever.resize(n);
  // Initial slope (GM) and vanishing angle exact, the shape between them by least squares.
  const dynamics::GzFit fit = dynamics::fit_gz_quintic(psi, lever, vanishing, gm);
  // Inertia and damping of this condition, resolved from the `roll:` section and the ship.
  const ShipRoll sr = ship_roll(ship, lc, damage);
  if (sr.status != RollStatus::ok)
    throw InputError(
        "load case '" + lc.name + "'" + (damage ? " with damage case '" + damage->name + "'" : ""),
        "the condition has no positive GM", "no roll model without a natural roll frequency");
  const dynamics::RollProperties& rp = sr.properties;
  const double dry = displacement * rp.kxx_m * rp.kxx_m;
  const double added = rp.added_inertia_t_m2.at(omega);
  dynamics::RollModel m =
      dynamics::model_from_gz(fit, ship.environment.gravity_m_per_s2, rp.kxx_m, added / dry, 0.0);
  const double omega0 = std::sqrt(std::max(0.0, m.c1));
  m.damping = rp.zeta ? 2.0 * *rp.zeta * omega0 : rp.damping_t_m2_per_s.at(omega) / (dry + added);
  m.frequency = omega;
  return {m, fit};
}

}  // namespace floodline::engine
