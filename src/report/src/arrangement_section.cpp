// The report's tables of the arrangement and of the loading conditions: what a class society checks first
// (every compartment as carved, every condition's masses, centres, tank fills and free-surface moments).
#include <fmt/format.h>

#include "builder.hpp"
#include "floodline/engine/analysis.hpp"
#include "floodline/engine/inventory.hpp"

namespace floodline::report::detail {

void arrangement(Builder& b) {
  const Ship& s = b.ship;
  b.html += "<section id=\"arrangement\"><h2>Compartments and loading conditions</h2>\n";
  if (s.compartments.empty()) {
    b.absent("The ship file lists no compartments.");
  } else {
    b.html +=
        "<p>Every compartment as carved from the hull (moulded volume); permeabilities μ at ds/dp/dl (SOLAS "
        "II-1/7-3); zones and side at the ds draught where the subdivision is given.</p>\n";
    std::vector<std::vector<std::string>> rows;
    json jc = json::array();
    for (const auto& i : engine::compartment_inventory(s)) {
      const auto& c = s.compartments[i.index];
      std::string zones = "–", side = "–", fills;
      if (i.placement) {
        zones = i.placement->first_zone == i.placement->last_zone
                    ? std::to_string(i.placement->first_zone)
                    : fmt::format("{}–{}", i.placement->first_zone, i.placement->last_zone);
        side = compartments::to_string(i.placement->side);
      }
      for (const auto& f : i.fills)
        fills += (fills.empty() ? "" : ", ") + html_escape(f.loadcase) + " " + num(100.0 * f.fill, 1) + " %";
      rows.push_back(
          {html_escape(c.name), compartments::to_string(c.type), zones, side,
           num(c.permeability.ds, 2) + " / " + num(c.permeability.dp, 2) + " / " + num(c.permeability.dl, 2),
           num(c.volume_m3, 1), num(i.centroid_m[0], 2), num(i.centroid_m[1], 2), num(i.centroid_m[2], 2),
           fills.empty() ? "–" : fills});
      jc.push_back({{"name", c.name},
                    {"type", compartments::to_string(c.type)},
                    {"volume_m3", c.volume_m3},
                    {"centroid_m", {i.centroid_m[0], i.centroid_m[1], i.centroid_m[2]}}});
    }
    b.doc["compartments"] = jc;
    b.table({"compartment", "type", "zones", "side", "μ ds / dp / dl", "volume (m³)", "x (m)", "y (m)",
             "z (m)", "tank fills"},
            rows);
  }
  for (const auto& lc : s.loadcases) {
    const auto sum = engine::loading_summary(s, lc);
    const auto tanks = engine::tank_states(s, lc);
    b.html += "<h3>Load case " + html_escape(lc.name) + "</h3>\n";
    std::vector<std::vector<std::string>> rows;
    for (const auto& it : lc.condition.items)
      rows.push_back({html_escape(it.name), num(it.mass_t, 2), num(it.centre_m[0], 3), num(it.centre_m[1], 3),
                      num(it.centre_m[2], 3), "", "–"});
    for (const auto& t : tanks)
      rows.push_back({"tank " + html_escape(t.name), num(t.mass_t, 2), num(t.centroid_m[0], 3),
                      num(t.centroid_m[1], 3), num(t.centroid_m[2], 3), num(100.0 * t.fill, 1) + " %",
                      num(t.free_surface_moment_tm, 1)});
    rows.push_back({"<b>total</b> (liquids level)", "<b>" + num(sum.displacement_t, 2) + "</b>",
                    num(sum.centre_of_gravity_m[0], 3), num(sum.centre_of_gravity_m[1], 3),
                    num(sum.centre_of_gravity_m[2], 3), "",
                    num(sum.free_surface_moment_tm, 1) + " (at equilibrium)"});
    b.table({"item", "mass (t)", "LCG (m)", "TCG (m)", "VCG (m)", "fill", "FSM (t·m)"}, rows);
  }
  b.html += "</section>\n";
}

}  // namespace floodline::report::detail
