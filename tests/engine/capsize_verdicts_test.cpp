// Verdicts on the example ships where the equilibrium solver finds no floating position: what the flooding
// layer's scans decide from the ship's own geometry (compartments/flooding.hpp), on a case of the index.
#include <gtest/gtest.h>

#include <algorithm>

#include "floodline/engine/analysis.hpp"
#include "floodline/io/ship_file.hpp"

namespace fc = floodline::compartments;
namespace fe = floodline::engine;

// The cargo ship's index case 191 (zones 1–6 breached to the centreline, `side: both`, at dp): the engine
// room, the aft peak, the starboard double bottoms and wings and holds 4–6. It floods aft to 19.7° by the
// stern, where GZ upright is −0.90 m and heels it to starboard, further at every heel to 89° (−1.53 m there).
// The solver finds no balance, the scan over −89°…89° breaks where the free-trim solution folds to port
// (−34°), and the ship has a stable trim upright, so it was reported no_equilibrium; it capsizes to
// starboard.
TEST(CapsizeVerdicts, CargoShipFloodedAftToTheCentrelineCapsizesToStarboard) {
  const fe::Ship ship = floodline::io::load_ship(FLOODLINE_EXAMPLES "/cargo-ship/ship.yaml");
  fc::DamageCase dc{"zones 1-6", {}};
  for (const char* name :
       {"AP", "DBS2", "ER2", "DBS3", "ER3", "DBS4", "WS4", "H4", "DBS5", "WS5", "H5", "DBS6", "WS6", "H6"}) {
    const auto it = std::find_if(ship.compartments.begin(), ship.compartments.end(),
                                 [&](const fc::Compartment& c) { return c.name == name; });
    ASSERT_NE(it, ship.compartments.end()) << name;
    dc.compartments.push_back(static_cast<std::size_t>(it - ship.compartments.begin()));
  }
  fc::FloodingOptions o;
  o.draught = fc::Draught::dp;
  const fc::DamageResult r = fe::damage_stability(ship, ship.loadcase("DP"), dc, o);
  EXPECT_EQ(r.status, fc::DamageStatus::capsizes) << r.message;
  EXPECT_NE(r.message.find("no stable heel from upright to 90° to starboard"), std::string::npos)
      << r.message;
  EXPECT_NE(r.message.find("(19.7° by the stern), GZ -0.896 m"), std::string::npos) << r.message;
}
