// The command-line contract of interfaces.md: JSON keys, exit statuses, errors on stderr.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.hpp"
#include "test_hulls.hpp"

namespace ft = floodline::testing;
using json = nlohmann::json;

namespace {

using ft::CliRun;
using ft::run;

const std::string kBox = std::string(FLOODLINE_EXAMPLES) + "/box-barge/ship.yaml";

}  // namespace

TEST(Cli, HydrostaticsJsonHasEveryContractKey) {
  const CliRun r = run("hydrostatics " + kBox + " --draft 5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["hydrostatics"].size(), 1u);
  const json& h = j["hydrostatics"][0];
  for (const char* key : {"draft_m",
                          "heel_deg",
                          "trim_m",
                          "volume_m3",
                          "displacement_t",
                          "lcb_m",
                          "tcb_m",
                          "kb_m",
                          "waterplane_area_m2",
                          "lcf_m",
                          "bmt_m",
                          "bml_m",
                          "kmt_m",
                          "kml_m",
                          "tpc_t_per_cm",
                          "mct_tm_per_cm",
                          "cb",
                          "cp",
                          "cm",
                          "cwp",
                          "wetted_area_m2"})
    EXPECT_TRUE(h.contains(key)) << key;
  EXPECT_NEAR(h["displacement_t"].get<double>(), 10250.0, 1e-6);
}

TEST(Cli, DraftRangeAndCsv) {
  const CliRun r = run("hydrostatics " + kBox + " --drafts 1:1:9 --csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 10);  // header + 9 rows
  EXPECT_EQ(r.out.rfind("status,draft_m,heel_deg", 0), 0u);
}

TEST(Cli, GzJsonHasEveryContractKey) {
  const CliRun r = run("gz " + kBox + " --loadcase LC --heel 0:10:60 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"draft_m", "heel_deg", "trim_m", "gm_m"})
    EXPECT_TRUE(j["equilibrium"].contains(key)) << key;
  ASSERT_EQ(j["gz"].size(), 7u);
  for (const char* key : {"heel_deg", "gz_m", "draft_m", "trim_m"})
    EXPECT_TRUE(j["gz"][0].contains(key)) << key;
  for (const char* key : {"gz_max_m", "heel_at_gz_max_deg", "range_deg"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["equilibrium"]["gm_m"].get<double>(), 3.1666667, 1e-6);
  EXPECT_NEAR(j["gz"][4]["gz_m"].get<double>(), 2.0957, 5e-5);
}

TEST(Cli, HumanTableIsAlignedWithUnits) {
  const CliRun r = run("gz " + kBox + " --loadcase LC");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("GZ m"), std::string::npos);
  EXPECT_EQ(r.out.find("nan"), std::string::npos);
  EXPECT_EQ(r.out.find("-0.0000"), std::string::npos);
}

TEST(Cli, BadInputExitsTwoWithAMessage) {
  CliRun r = run("hydrostatics /nonexistent.yaml --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent.yaml"), std::string::npos) << r.err;
  r = run("gz " + kBox + " --loadcase NOPE");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("NOPE"), std::string::npos) << r.err;
  r = run("hydrostatics " + kBox + " --drafts 1:0:5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--drafts"), std::string::npos) << r.err;
  r = run("hydrostatics " + kBox);
  EXPECT_EQ(r.status, 2);
  r = run("frobnicate " + kBox);
  EXPECT_EQ(r.status, 2);
}

TEST(Cli, ShipThatSinksExitsThreeWithAStatus) {
  const auto dir = ft::temp_dir("cli-sinks");
  std::ifstream in(kBox);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("displacement_t: 10250"), 21, "displacement_t: 30000");
  const std::string path = (dir / "heavy.yaml").string();
  std::ofstream(path) << text;
  const CliRun r = run("gz " + path + " --loadcase LC --json");
  EXPECT_EQ(r.status, 3) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["equilibrium"]["status"], "sinks");
  EXPECT_NE(r.err.find("buoyancy"), std::string::npos) << r.err;
}

TEST(Cli, MeshHullWithDefectsIsRejected) {
  const auto dir = ft::temp_dir("cli-mesh");
  // An open box: five faces of a cube.
  std::ofstream((dir / "open.off").string())
      << "OFF\n8 10 0\n0 0 0\n10 0 0\n10 4 0\n0 4 0\n0 0 4\n10 0 4\n10 4 4\n0 4 4\n"
         "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n";
  std::ofstream((dir / "ship.yaml").string())
      << "ship: {name: t, type: cargo, subdivision_length_m: 10, breadth_m: 4}\nhull:\n  mesh: open.off\n";
  const CliRun r = run("hydrostatics " + (dir / "ship.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("open.off"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("open"), std::string::npos) << r.err;
}

TEST(Cli, DamageJsonHasEveryContractKey) {
  const CliRun r = run("damage " + kBox + " --loadcase LC --all --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["cases"].size(), 1u);
  const json& c = j["cases"][0];
  for (const char* key :
       {"name", "compartments", "status", "draft_m", "heel_deg", "trim_m", "gm_m", "gz_max_m", "range_deg"})
    EXPECT_TRUE(c.contains(key)) << key;
  EXPECT_EQ(c["compartments"][0], "C1");
  EXPECT_EQ(c["status"], "survives");
  EXPECT_NEAR(c["draft_m"].get<double>(), 10000.0 / (2000.0 - 0.95 * 400.0), 1e-9);
}

TEST(Cli, DamageGivesNoFiguresAStatusDoesNotHave) {
  // A box barge with a high KG, half its length split into a port and a starboard wing: flooding the
  // starboard wing capsizes it (the equilibrium the solver finds, 60° of heel, has negative GM), flooding
  // everything sinks it. `damage` printed GZmax 0, θv 0 and range 0 for the capsize and draft, heel, trim
  // and GM 0 for the sinking, placeholders that read as results; the keys stay, the values are null (JSON),
  // empty (CSV) or "-" (text), as in the index (docs/reliability.md).
  const auto dir = ft::temp_dir("cli-damage-status");
  const std::string path = (dir / "wing.yaml").string();
  std::ofstream(path)
      << "ship: {name: wing barge, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
         "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
         "compartments:\n"
         "  - {name: PORT, box: {x_m: [0, 50], y_m: [-10, 0], z_m: [0, 10]}, permeability: 0.95}\n"
         "  - {name: STBD, box: {x_m: [0, 50], y_m: [0, 10], z_m: [0, 10]}, permeability: 0.95}\n"
         "  - {name: FWD, box: {x_m: [50, 100], y_m: [-10, 10], z_m: [0, 10]}, permeability: 0.95}\n"
         "loadcases:\n  - {name: LC, displacement_t: 10250, lcg_m: 50, tcg_m: 0, vcg_m: 7.5}\n"
         "damage_cases:\n"
         "  - {name: WING, compartments: [STBD]}\n"
         "  - {name: ALL, compartments: [PORT, STBD, FWD]}\n";
  const CliRun r = run("damage " + path + " --loadcase LC --all --json");
  EXPECT_EQ(r.status, 3) << r.err;  // the sinking case has no answer
  const json j = json::parse(r.out);
  ASSERT_EQ(j["cases"].size(), 2u);
  const json& wing = j["cases"][0];
  const json& all = j["cases"][1];
  EXPECT_EQ(wing["status"], "capsizes");
  EXPECT_EQ(all["status"], "sinks");
  // The capsize has a position (the unstable equilibrium the solver converged on) but no GZ curve.
  EXPECT_GT(wing["heel_deg"].get<double>(), 30.0);
  EXPECT_LT(wing["gm_m"].get<double>(), 0.0);
  for (const char* key : {"gz_max_m", "heel_at_gz_max_deg", "theta_v_deg", "theta_v_by", "range_deg"}) {
    ASSERT_TRUE(wing.contains(key)) << key;
    EXPECT_TRUE(wing[key].is_null()) << key << " = " << wing[key];
    ASSERT_TRUE(all.contains(key)) << key;
    EXPECT_TRUE(all[key].is_null()) << key << " = " << all[key];
  }
  for (const char* key :
       {"draft_m", "draft_aft_m", "draft_fwd_m", "heel_deg", "trim_m", "gm_m", "gm_lost_buoyancy_m",
        "gm_added_weight_m", "gm_intact_displacement_m", "flood_water_t"}) {
    ASSERT_TRUE(all.contains(key)) << key;
    EXPECT_TRUE(all[key].is_null()) << key << " = " << all[key];
    EXPECT_TRUE(wing[key].is_number()) << key;
  }
  const CliRun csv = run("damage " + path + " --loadcase LC --all --csv");
  EXPECT_NE(csv.out.find("\nALL,PORT;STBD;FWD,sinks,,,,,,,,\n"), std::string::npos) << csv.out;
  const std::size_t wing_row = csv.out.find("\nWING,STBD,capsizes,");
  ASSERT_NE(wing_row, std::string::npos) << csv.out;
  const std::string wing_csv = csv.out.substr(wing_row + 1, csv.out.find('\n', wing_row + 1) - wing_row - 1);
  // GM, three empty fields (GZmax, θv, range), then the deck edge's freeboard, which a position has.
  const std::size_t last = wing_csv.rfind(',');
  ASSERT_NE(last, std::string::npos) << wing_csv;
  ASSERT_GT(last, 4u);
  EXPECT_EQ(wing_csv.substr(last - 3, 4), ",,,,") << wing_csv;
  EXPECT_NE(wing_csv[last - 4], ',') << wing_csv;
  EXPECT_GT(wing_csv.size(), last + 1) << wing_csv;
  EXPECT_EQ(std::count(wing_csv.begin(), wing_csv.end(), ','), 10) << wing_csv;
  const CliRun text = run("damage " + path + " --loadcase LC --all");
  const std::size_t row = text.out.find("WING ");
  ASSERT_NE(row, std::string::npos) << text.out;
  const std::string line = text.out.substr(row, text.out.find('\n', row) - row);
  EXPECT_NE(line.find("       -       -       -"), std::string::npos) << line;
  EXPECT_EQ(line.find("0.0000 "), std::string::npos) << line;
}

TEST(Cli, AShipStandingOnEndHasNoDraftOrTrim) {
  // The box barge with its forward 40 m open to the sea balances only past standing on its bow (trim angle
  // about −95°). A trim in metres is tan of that angle, which reads as +1 241 m by the stern: `damage` showed
  // that, with a draft of −466 m. On end the waterplane has no draft or trim: null (JSON), empty (CSV), "-"
  // (text); heel and GM stay.
  const auto dir = ft::temp_dir("cli-damage-on-end");
  const std::string path = (dir / "bow.yaml").string();
  std::ofstream(path)
      << "ship: {name: bow barge, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
         "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
         "compartments:\n"
         "  - {name: F, box: {x_m: [60, 100], y_m: [-10, 10], z_m: [0, 10]}, permeability: 0.95}\n"
         "loadcases:\n  - {name: LC, displacement_t: 10250, lcg_m: 50, tcg_m: 0, vcg_m: 6}\n"
         "damage_cases:\n  - {name: D1, compartments: [F]}\n";
  const CliRun r = run("damage " + path + " --loadcase LC --all --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = json::parse(r.out)["cases"][0];
  EXPECT_EQ(c["status"], "capsizes");
  EXPECT_NE(c["message"].get<std::string>().find("founders by the head"), std::string::npos) << c["message"];
  for (const char* key : {"draft_m", "draft_aft_m", "draft_fwd_m", "trim_m"}) {
    ASSERT_TRUE(c.contains(key)) << key;
    EXPECT_TRUE(c[key].is_null()) << key << " = " << c[key];
  }
  EXPECT_TRUE(c["heel_deg"].is_number());
  EXPECT_TRUE(c["gm_m"].is_number());
  const CliRun csv = run("damage " + path + " --loadcase LC --all --csv");
  const std::string draft_empty = "\nD1,F,capsizes,,";
  const std::size_t csv_row = csv.out.find(draft_empty);
  ASSERT_NE(csv_row, std::string::npos) << csv.out;
  const std::string fields = csv.out.substr(csv_row + draft_empty.size());  // heel,,GM,,,
  EXPECT_NE(fields.find(",,-1.04"), std::string::npos) << csv.out;
  const CliRun text = run("damage " + path + " --loadcase LC --all");
  const std::size_t row = text.out.find("D1 ");
  ASSERT_NE(row, std::string::npos) << text.out;
  const std::string line = text.out.substr(row, text.out.find('\n', row) - row);
  EXPECT_NE(line.find("capsizes         -    0.000        - "), std::string::npos) << line;
}

TEST(Cli, GzOfADamageCaseStartsAtTheDamagedEquilibrium) {
  const CliRun r = run("gz " + kBox + " --loadcase LC --damage D1 --heel 0:5:40 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["gz"].size(), 9u);
  EXPECT_NEAR(j["equilibrium"]["draft_m"].get<double>(), 10000.0 / (2000.0 - 0.95 * 400.0), 1e-9);
  EXPECT_NEAR(j["gz"][0]["gz_m"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(run("gz " + kBox + " --loadcase LC --damage D9").status, 2);
  EXPECT_EQ(run("gz " + kBox + " --loadcase LC --damage D1 --heel 5:5:40").status, 2);
}

TEST(Cli, LoadcaseReportsGmSolidAndFluid) {
  const CliRun r = run("loadcase " + kBox + " --loadcase LC --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_NEAR(j["loadcase"]["displacement_t"].get<double>(), 10250.0, 1e-9);
  EXPECT_NEAR(j["equilibrium"]["gm_m"].get<double>(), j["equilibrium"]["gm_solid_m"].get<double>(), 1e-12);
}

TEST(Cli, CasesListsEveryGroupWithPAndR) {
  const CliRun r = run("cases " + kBox + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["cases"].size(), 12u);  // 5 zones: 15 groups, the ones with p = 0 dropped
  for (const auto& c : j["cases"])
    for (const char* key : {"zones", "side", "barrier", "b_m", "compartments", "p", "r"})
      EXPECT_TRUE(c.contains(key)) << key;
  EXPECT_NEAR(j["sum_p"].get<double>(), 1.0, 1e-12);
}

TEST(Cli, IndexJsonHasEveryContractKey) {
  const CliRun r = run("index " + kBox + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* key : {"required_index", "attained_index", "passes", "partial", "cases"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* d : {"ds", "dp", "dl"}) {
    EXPECT_TRUE(j["partial"][d].contains("draft_m")) << d;
    EXPECT_TRUE(j["partial"][d].contains("index")) << d;
  }
  for (const char* key : {"draught", "zones", "side", "barrier", "compartments", "p", "r", "v", "s"})
    EXPECT_TRUE(j["cases"][0].contains(key)) << key;
  EXPECT_NEAR(j["required_index"].get<double>(), 0.492063, 1e-6);
  EXPECT_EQ(run("index " + kBox + " --edition 1990").status, 2);
}

TEST(Cli, IndexOfTheCargoShipIsBitIdenticalForOneAndTwoThreads) {
  const std::string ship = std::string(FLOODLINE_EXAMPLES) + "/cargo-ship/ship.yaml";
  const CliRun a = run("index " + ship + " --json --threads 1");
  const CliRun b = run("index " + ship + " --json --threads 2");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);  // every digit of every case
  const json j = json::parse(a.out);
  EXPECT_GT(j["cases"].size(), 300u);
  EXPECT_TRUE(j["passes"].get<bool>());
  // θe, GZmax and range are figures of a floating position: null for a case without one (the cargo ship has
  // 13 that capsize and one without equilibrium), numbers for every other.
  int without = 0;
  for (const auto& c : j["cases"]) {
    const std::string status = c["status"].get<std::string>();
    const bool floats = status == "survives" || status == "no_positive_stability";
    without += floats ? 0 : 1;
    for (const char* key : {"theta_e_deg", "gz_max_m", "range_deg"}) {
      ASSERT_TRUE(c.contains(key)) << key;
      EXPECT_EQ(c[key].is_null(), !floats) << key << " of a case that " << status;
    }
  }
  EXPECT_EQ(without, 14);
}

TEST(Cli, RollFloquetJsonHasEveryContractKey) {
  const CliRun r = run("roll floquet --alpha 0.25 --gamma 0.1 --mu 0.01 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["multipliers"].size(), 2u);
  EXPECT_EQ(j["multipliers"][0].size(), 2u);
  EXPECT_GT(j["max_modulus"].get<double>(), 1.0);
  EXPECT_FALSE(j["stable"].get<bool>());
  EXPECT_EQ(run("roll floquet --alpha 0.25 --gamma 0.1 --mu -0.1").status, 2);
}

TEST(Cli, RollGammaReproducesTable7FromTheGmTable) {
  const CliRun r = run("roll gamma --gm-table " FLOODLINE_TEST_DATA
                       "/reference-study/table5_gm_damage.csv --alpha 3.783 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["loadcases"].size(), 8u);
  for (const char* key : {"name", "gm_intact_m", "cases", "max"})
    EXPECT_TRUE(j["loadcases"][0].contains(key)) << key;
  EXPECT_EQ(j["loadcases"][0]["max"]["case"], "D7");
  EXPECT_EQ(j["loadcases"][0]["max"]["compartment"], "T4B");
  EXPECT_EQ(run("roll gamma --gm-table /nonexistent.csv --alpha 3.783").status, 2);
}

TEST(Cli, RollGammaFromTheDamageEngine) {
  const CliRun r =
      run("roll gamma " + std::string(FLOODLINE_EXAMPLES) + "/cargo-ship/ship.yaml --alpha 3.783 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["loadcases"].size(), 3u);
  EXPECT_EQ(j["loadcases"][0]["cases"].size(), 3u);
}

TEST(Cli, RollMathieuOfADamagedCondition) {
  const CliRun r = run("roll mathieu " + kBox + " --loadcase LC --damage D1 --omega 1.0 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  // ω_m = √(g GM / (k² (1 + 0.2))) with k = 7 m, GM = 3.1667 m and the 20 % added-inertia allowance (the
  // box barge gives k_xx but no A44).
  EXPECT_NEAR(j["omega_m_rad_s"].get<double>(), std::sqrt(9.80665 * (3.0 + 1.0 / 6.0) / (49.0 * 1.2)), 1e-9);
  for (const char* key : {"alpha", "gamma", "mu", "max_modulus", "stable"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(run("roll mathieu " + kBox + " --loadcase LC --omega 0").status, 2);
}

TEST(Cli, RollDampingBothFormsAndTheirErrors) {
  // From particulars: the published Ikeda case with ζ from --gm (ζ = B̂44 ω̂ B / GM at ω = ω_n).
  CliRun r =
      run("roll damping --lpp 300 --beam 50 --draft 12.5 --cb 0.65 --cm 0.98 --og -2.5 --phi-deg 10 "
          "--bk-length 60 --bk-height 1.25 --omega 0.3757868544800363 --gm 3 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  json j = json::parse(r.out);
  EXPECT_NEAR(j["b44_hat"].get<double>(), 0.010156, 0.5e-6);
  for (const char* key : {"friction", "wave", "eddy", "bilge_keel", "lift"})
    EXPECT_TRUE(j["components_hat"].contains(key)) << key;
  EXPECT_NEAR(j["zeta"].get<double>(), j["b44_hat"].get<double>() * 0.6 * 50 / 3, 1e-12);
  EXPECT_TRUE(j["within_limits"].get<bool>());
  // From a ship: the box barge's damaged condition.
  r = run("roll damping " + kBox + " --loadcase LC --damage D1 --phi-deg 15 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  j = json::parse(r.out);
  EXPECT_EQ(j["phi_deg"].get<double>(), 15.0);
  EXPECT_FALSE(j["within_limits"].get<bool>());  // Cb = 1: said, not hidden
  EXPECT_FALSE(j["warnings"].empty());
  // Errors: a missing particular, particulars with a ship, a load case without one, bad values.
  EXPECT_EQ(run("roll damping --lpp 300 --beam 50").status, 2);
  EXPECT_EQ(run("roll damping " + kBox + " --loadcase LC --lpp 100").status, 2);
  EXPECT_EQ(run("roll damping --loadcase LC --lpp 300 --beam 50 --draft 12.5 --cb 0.65 --cm 0.98 --og -2.5 "
                "--phi-deg 10 --omega 0.4")
                .status,
            2);
  EXPECT_EQ(run("roll damping --lpp 300 --beam 50 --draft 12.5 --cb 1.5 --cm 0.98 --og -2.5 --phi-deg 10 "
                "--omega 0.4")
                .status,
            2);
  EXPECT_EQ(run("roll damping --lpp 300 --beam 50 --draft 12.5 --cb 0.65 --cm 0.98 --og -2.5 --phi-deg 10 "
                "--omega 0.4 --bk-length 10")
                .status,
            2);
}

TEST(Cli, IntactHasTheContractKeys) {
  const CliRun r =
      run("intact " + std::string(FLOODLINE_TEST_DATA) + "/weather/box.yaml --loadcase LC --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["general"].size(), 6u);
  for (const char* key : {"lw1_m", "lw2_m", "phi0_deg", "phi1_deg", "phi2_deg", "area_a_m_rad",
                          "area_b_m_rad", "roll_period_s", "passes"})
    EXPECT_TRUE(j["weather"].contains(key)) << key;
  EXPECT_EQ(run("intact " + kBox + " --loadcase NOPE").status, 2);
  const json b = json::parse(run("intact " + kBox + " --loadcase LC --json").out);
  EXPECT_TRUE(b["weather"].is_null());
  EXPECT_NE(b["weather_absent"].get<std::string>().find("windage"), std::string::npos);
}

TEST(Cli, RollSimulateAndBasinRun) {
  CliRun r = run("roll simulate --damping 0.1 --forcing 0.05 --omega 0.85 --periods 5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(json::parse(r.out)["capsized"].get<bool>());
  r = run("roll basin --damping 0.1 --forcing 0.05 --omega 0.85 --phi -1:0.5:1 --rate -1:0.5:1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["safe"].size(), 5u);
  EXPECT_EQ(run("roll simulate --damping -0.1").status, 2);
  // −1 was the "not given" sentinel and ran undamped with exit 0 (issue #19, item 12): every negative
  // damping is bad input now, and a damping given twice too.
  EXPECT_EQ(run("roll simulate --zeta -1").status, 2);
  EXPECT_EQ(run("roll simulate --damping -1").status, 2);
  EXPECT_EQ(run("roll simulate --zeta 0.1 --damping 0.1").status, 2);
  EXPECT_EQ(run("roll simulate --omega 0").status, 2);
}

TEST(Cli, RollModelFittedToTheShipsGzCurve) {
  // Box barge LC: GZ vanishes beyond 60° (fitted quintic keeps that angle); small forcing: no capsize.
  CliRun r = run("roll simulate --model gz --ship " + kBox +
                 " --loadcase LC --omega 1.2 --forcing 0.02 --periods 5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(json::parse(r.out)["capsized"].get<bool>());
  r = run("roll simulate --model gz --ship " + kBox +
          " --loadcase LC --damage D1 --omega 1.2 --forcing 0.02 --periods 5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(run("roll simulate --model gz --loadcase LC --omega 1").status, 2);  // no ship
  EXPECT_EQ(run("roll simulate --model gz --ship " + kBox + " --loadcase LC --zeta 0.1").status, 2);
}

TEST(Cli, KnCrossCurvesEqualGzPlusKgSinOnTheBox) {
  const CliRun r = run("kn " + kBox + " --displacements 10250 --heel 0:20:60 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  const json& kn = j["cross_curves"][0]["kn"];
  ASSERT_EQ(kn.size(), 4u);
  EXPECT_NEAR(kn[2]["kn_m"].get<double>(), 2.0957 + 6.0 * std::sin(40 * 3.14159265358979323846 / 180), 5e-5);
  EXPECT_EQ(run("kn " + kBox + " --displacements 0").status, 2);
}

TEST(Cli, RoRoHullFromTable2FloatsWithTable2sGm) {
  const CliRun r =
      run("loadcase " + std::string(FLOODLINE_EXAMPLES) + "/ro-ro/ship.yaml --loadcase TABLE2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  // Table 2: T = 6.5 m, GM = 3.04 m; the fitted hull's volume is within 0.5 %, so T within a few cm and GM
  // within KM's 1 % (0.14 m).
  EXPECT_NEAR(j["equilibrium"]["draft_m"].get<double>(), 6.5, 0.05);
  EXPECT_NEAR(j["equilibrium"]["gm_m"].get<double>(), 3.04, 0.14);
}

namespace {
const std::string kCross = std::string(FLOODLINE_TEST_DATA) + "/flooding/cross-flooding-barge.yaml";

// Writes `text` as a ship file in the test's temp folder and returns its path.
std::string write_ship(const std::string& name, const std::string& text) {
  const auto path = ft::temp_dir("cli") / name;
  std::ofstream(path) << text;
  return path.string();
}

// The text of the file at `path` with its first `marker` replaced by `replacement` (a test failure when the
// marker is not there).
std::string file_with(const std::string& path, const std::string& marker, const std::string& replacement) {
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker << " not in " << path;
  return at == std::string::npos ? text : text.replace(at, marker.size(), replacement);
}
}  // namespace

TEST(Cli, FloodEndsAtTheStaticEquilibriumOfBothWingTanks) {
  // DS floods the starboard wing tank at once; the duct fills the port one. The final stage is `damage`'s
  // equilibrium of DSP (both tanks), upright; the stage before cross-flooding is DS's.
  const CliRun r = run("flood " + kCross + " --loadcase LC --case DS --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["status"], "settled");
  EXPECT_EQ(j["network"]["rooms"], json({"WP", "HOLD"}));
  EXPECT_EQ(j["network"]["open_to_sea"], json({"WS"}));
  ASSERT_FALSE(j["equalisation_time_s"].is_null());
  EXPECT_LT(j["equalisation_time_s"].get<double>(), 600.0);
  EXPECT_EQ(j["s_intermediate"], 1.0);  // a cargo ship heeled 6.9° at worst: within 30°, GZ ample
  for (const char* key : {"time_s", "draft_m", "heel_deg", "trim_m", "water_m3", "level_m", "flow_m3_per_s"})
    EXPECT_TRUE(j["history"][0].contains(key)) << key;
  const json& stages = j["stages"];
  ASSERT_GE(stages.size(), 2u);
  EXPECT_EQ(stages.back()["label"], "final");
  const CliRun both = run("damage " + kCross + " --loadcase LC --case DSP --json");
  const CliRun one = run("damage " + kCross + " --loadcase LC --case DS --json");
  ASSERT_EQ(both.status, 0) << both.err;
  const json b = json::parse(both.out)["cases"][0];
  const json o = json::parse(one.out)["cases"][0];
  EXPECT_NEAR(stages.back()["result"]["draft_m"].get<double>(), b["draft_m"].get<double>(), 1e-7);
  EXPECT_NEAR(stages.back()["result"]["heel_deg"].get<double>(), 0.0, 1e-6);
  EXPECT_NEAR(stages.front()["result"]["heel_deg"].get<double>(), o["heel_deg"].get<double>(), 1e-7);
  EXPECT_NEAR(stages.front()["result"]["flood_water_t"].get<double>(), o["flood_water_t"].get<double>(),
              1e-6);
  // The door to the hold (8 m) holds: the hold stays dry.
  EXPECT_EQ(j["events"].size(), 0u);
  EXPECT_EQ(stages.back()["water_m3"][1], 0.0);
}

TEST(Cli, FloodWithTrappedAirStopsShortOfUpright) {
  // WP has no air pipe (air_vented: false): with --air its 800 m³ of air, compressed, holds the duct's inflow
  // to a balance short of the sea's level, and the barge keeps a heel; without --air she ends upright.
  const CliRun air = run("flood " + kCross + " --loadcase LC --case DS --air --json");
  ASSERT_EQ(air.status, 0) << air.err;
  const json j = json::parse(air.out);
  EXPECT_EQ(j["status"], "settled");
  const double heel = j["stages"].back()["result"]["heel_deg"].get<double>();
  EXPECT_GT(std::abs(heel), 1.0);
  EXPECT_LT(std::abs(heel), 6.859);  // less than before cross-flooding
  const json free_air = json::parse(run("flood " + kCross + " --loadcase LC --case DS --json").out);
  EXPECT_NEAR(free_air["stages"].back()["result"]["heel_deg"].get<double>(), 0.0, 1e-6);
}

TEST(Cli, FloodCsvHasAColumnPerRoomAndOpening) {
  const CliRun r = run("flood " + kCross + " --loadcase LC --case DS --breach-area 0.5 --time 20 --csv");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string header = r.out.substr(0, r.out.find('\n'));
  EXPECT_EQ(header,
            "time_s,draft_m,heel_deg,trim_m,water_m3:WS,level_m:WS,water_m3:WP,level_m:WP,water_m3:HOLD,"
            "level_m:HOLD,flow_m3_per_s:duct,flow_m3_per_s:hold door,flow_m3_per_s:breach WS");
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1 + 41);  // t = 0, 0.5, …, 20
}

TEST(Cli, FloodOpeningErrorsNameTheLineAndKey) {
  std::ifstream in(kCross);
  const std::string base((std::istreambuf_iterator<char>(in)), {});
  auto expect_error = [&](const std::string& from, const std::string& to, const std::string& needle) {
    const auto pos = base.find(from);
    ASSERT_NE(pos, std::string::npos) << from;
    std::string text = base;
    text.replace(pos, from.size(), to);
    const CliRun r = run("flood " + write_ship("bad-flood.yaml", text) + " --loadcase LC --case DS");
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_NE(r.err.find("bad-flood.yaml:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  };
  expect_error("    to: WP\n", "    to: WX\n", "unknown compartment 'WX'");
  expect_error("    air_vented: false", "    air_vented: sometimes", "expected true or false");
  expect_error("    collapse_head_m: 8.0\n", "", "collapse_head_m");
  expect_error("    area_m2: 0.3\n", "    area_m2: -0.3\n", "area_m2");
  expect_error("    kind: cross_flooding\n", "    kind: pipe\n", "unknown flood opening kind 'pipe'");
  expect_error("    loss_coefficients: [0.5, 1.0]   # inlet and outlet: F = 1/√1.5 (MSC.362(92))\n",
               "    loss_coefficients: [0.5, 1.0]\n    discharge_coefficient: 0.7\n", "not both");
  const CliRun r = run("flood " + kCross + " --loadcase LC --case DS --dt 0");
  EXPECT_EQ(r.status, 2) << r.err;
}

// ---- #19: hostile and careless input ------------------------------------------------------------------

TEST(CliReliability, ThreadCountsBeyondTheLimitAreBadInput) {
  // Used to abort ("terminate called without an active exception", exit 134).
  for (const char* cmd : {"index ",
                          "roll basin --damping 0.1 --forcing 0.1 --omega 0.85 --phi -1:0.5:1 "
                          "--rate -1:0.5:1 --periods 2 "}) {
    const std::string ship = std::string(cmd) == "index " ? kBox : std::string();
    const CliRun r = run(std::string(cmd) + ship + " --threads 2147483647");
    EXPECT_EQ(r.status, 2) << cmd << r.err;
    EXPECT_NE(r.err.find("1024"), std::string::npos) << r.err;
  }
  const CliRun ok = run("roll chart --alpha 0:0.5:1 --gamma 0:0.5:1 --threads 1000");
  EXPECT_EQ(ok.status, 0) << ok.err;  // within the limit: clamped to the cores, same answer
}

TEST(CliReliability, ADirectoryIsNotAShipFile) {
  // Used to exit 1 with "internal error: basic_filebuf::underflow".
  const CliRun r = run("gz " + ft::temp_dir("cli").string() + " --loadcase LC");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST(CliReliability, FileContentsDoNotLeakIntoMessages) {
  // An offsets file that is not a table: the message says so without quoting it (it quoted the first line
  // of /etc/shadow) and without raw control bytes; a device is refused before it is read (/dev/zero).
  const auto dir = ft::temp_dir("cli");
  {
    std::ofstream(dir / "secret.csv") << "root:$6$secret-hash-do-not-print:19000:0:99999:7:::\n";
    std::ofstream(dir / "binary.csv") << std::string("\x1b[31m\x07\x01\x02 junk", 13) << "\n";
  }
  for (const std::string& f :
       {std::string("secret.csv"), std::string("binary.csv"), std::string("/dev/zero")}) {
    const std::string path = f[0] == '/' ? f : (dir / f).string();
    {
      std::ofstream(dir / "leak.yaml")
          << "ship: {name: x, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
          << "hull:\n  offsets: " << path << "\n";
    }
    const CliRun r = run("hydrostatics " + (dir / "leak.yaml").string() + " --draft 1");
    EXPECT_EQ(r.status, 2) << f << r.err;
    EXPECT_EQ(r.err.find("secret-hash"), std::string::npos) << r.err;
    for (char c : r.err) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << f;
  }
}

TEST(CliReliability, ControlCharactersInANameAreBadInput) {
  const auto dir = ft::temp_dir("cli");
  {
    std::ofstream(dir / "bell.yaml")
        << "ship: {name: \"barge\\u001b[2J\", type: cargo, subdivision_length_m: 100, "
           "breadth_m: 20}\nhull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n";
  }
  const CliRun r = run("hydrostatics " + (dir / "bell.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("ship.name"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << "the escape reached the terminal";
}

TEST(CliReliability, ACsvWithAByteOrderMarkIsRead) {
  const auto dir = ft::temp_dir("cli");
  {
    std::ofstream out(dir / "bom.csv");
    out << "\xEF\xBB\xBF"
        << "case,compartment,LC1\nIntact,,2.0\nD1,C1,1.5\n";
  }
  const CliRun r = run("roll gamma --gm-table " + (dir / "bom.csv").string() + " --alpha 1 --json");
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(CliReliability, NonFiniteAndAbsurdNumbersAreBadInput) {
  // They gave NaN results with exit 0 (|ρ| = -nan for α = 1e308).
  for (const std::string& args :
       {"hydrostatics " + kBox + " --draft nan", "hydrostatics " + kBox + " --draft inf",
        "hydrostatics " + kBox + " --draft 1e308", "hydrostatics " + kBox + " --draft 5 --heel nan",
        "hydrostatics " + kBox + " --draft 5 --trim nan", "hydrostatics " + kBox + " --draft 5 --vcg nan",
        std::string("roll floquet --alpha 1e308 --gamma 1e308"), std::string("roll simulate --x0 nan"),
        std::string("roll simulate --forcing 1e308"), "gz " + kBox + " --loadcase LC --heel 0:5:inf"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.out << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << args;
  }
}

TEST(CliReliability, AnIndexWhoseDeepestConditionSinksHasNoAnswer) {
  // It exited 2 (bad input) although the file is valid: the ship simply sinks. interfaces.md: exit 3.
  const auto dir = ft::temp_dir("cli");
  std::ifstream in(kBox);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text.replace(text.find("displacement_t: 10250"), 21, "displacement_t: 30000");
  std::ofstream(dir / "sinking.yaml") << text;
  const CliRun r = run("index " + (dir / "sinking.yaml").string());
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("sinks"), std::string::npos) << r.err;
  const CliRun j = run("index " + (dir / "sinking.yaml").string() + " --json");
  EXPECT_EQ(j.status, 3);
  EXPECT_EQ(json::parse(j.out)["status"], "no_initial_condition");
}

TEST(CliReliability, DuplicatesAreBadInput) {
  // Each was accepted: C1 listed twice flooded twice, a tank listed twice was loaded twice, the second of two
  // equal keys was ignored.
  const auto dir = ft::temp_dir("cli");
  std::ifstream in(kBox);
  const std::string box((std::istreambuf_iterator<char>(in)), {});
  auto variant = [&](const std::string& from, const std::string& to) {
    std::string t = box;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {variant("compartments: [C1]", "compartments: [C1, C1]"), "twice"},
      {variant("  breadth_m: 20\n", "  breadth_m: 20\n  breadth_m: 30\n"), "given twice"},
      {variant("  - name: D1\n    compartments: [C1]",
               "  - name: D1\n    compartments: [C1]\n  - name: D1\n    compartments: [C1]"),
       "defined twice"},
      {variant(
           "    permeability: 0.95\n",
           "    permeability: 0.95\n  - name: C1\n    box: {x_m: [0, 10], y_m: [-10, 10], z_m: [0, 10]}\n"),
       "defined twice"},
  };
  int k = 0;
  for (const auto& [text, what] : cases) {
    const auto path = dir / ("dup" + std::to_string(++k) + ".yaml");
    std::ofstream(path) << text;
    const CliRun r = run("damage " + path.string() + " --loadcase LC --all");
    EXPECT_EQ(r.status, 2) << k << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << k << r.err;
    EXPECT_NE(r.err.find(path.string() + ":"), std::string::npos) << "names the file and line: " << r.err;
  }
}

TEST(CliReliability, RollSectionErrorsBlameTheirOwnKey) {
  // A negative roll.zeta was reported as roll.kxx_m.
  const auto dir = ft::temp_dir("cli");
  std::ofstream(dir / "zeta.yaml")
      << "ship: {name: x, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
         "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
         "roll:\n  kxx_m: 7\n  zeta: -1\n";
  const CliRun r = run("hydrostatics " + (dir / "zeta.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("zeta.yaml:6 (key roll.zeta)"), std::string::npos) << r.err;
}

TEST(CliReliability, CountsThatWouldExhaustMemoryAreRefusedBeforeAllocation) {
  // #19 items 7-8: an OFF header claiming 10⁹ vertices, a Wigley hull of 10⁹ stations, 5 000 zones.
  const auto dir = ft::temp_dir("cli-budget");
  std::ofstream(dir / "h.off") << "OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::ofstream(dir / "off.yaml") << "ship: {name: b, breadth_m: 1}\nhull:\n  mesh: h.off\n";
  CliRun r = run("hydrostatics " + (dir / "off.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("OFF header claims 1000000000 vertices"), std::string::npos) << r.err;
  std::ofstream(dir / "w.yaml")
      << "ship: {name: b, breadth_m: 10}\nhull:\n  wigley: {length_m: 100, breadth_m: 10, "
         "draft_m: 6, depth_m: 10, stations: 1000000000}\n";
  r = run("hydrostatics " + (dir / "w.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("hull.wigley.stations"), std::string::npos) << r.err;
  std::string zones = "[0";
  for (int i = 1; i <= 5000; ++i) zones += ", " + std::to_string(0.02 * i);
  zones += "]";
  std::ofstream(dir / "z.yaml")
      << "ship: {name: b, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
         "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
         "loadcases:\n  - {name: L, displacement_t: 10000, lcg_m: 50, tcg_m: 0, vcg_m: 5}\n"
         "subdivision:\n  zones_x_m: "
      << zones << "\n  initial_conditions: {ds: L, dp: L, dl: L}\n";
  r = run("cases " + (dir / "z.yaml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("more than 200 damage zones"), std::string::npos) << r.err;
}

TEST(Cli, WavesOfTheBoxBargeHaveTheirClosedForm) {
  // λ = 50 m divides the 100 m barge, crest or trough amidships: no pitch, the draft stays 5 m, and
  // GM = T/2 + a²/(4T) + B²/(12T) − KG = 2.5 + 1.25²/20 + 400/60 − 6 (docs/waves.md).
  const CliRun r =
      run("waves " + kBox + " --loadcase LC --wavelength 50 --height 2.5 --crest 0:0.5:1 --heel 0 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["crests"].size(), 3u);
  // The surface is the sine's piecewise-linear interpolant within 1e-5 m (the default): KB, through the mean
  // of η², moves by at most a·tol/T = 2.5e-6 m.
  for (const auto& c : j["crests"]) {
    EXPECT_NEAR(c["gm_m"].get<double>(), 2.5 + 1.25 * 1.25 / 20 + 400.0 / 60 - 6, 1.25 * 1e-5 / 5);
    EXPECT_NEAR(c["draft_m"].get<double>(), 5.0, 1e-9);
    EXPECT_NEAR(c["trim_m"].get<double>(), 0.0, 1e-9);
  }
  EXPECT_NEAR(j["gm_amplitude_m"].get<double>(), 0.0, 1e-7);
  // Zero height: still water (the plane kernel), GM of the intact equilibrium exactly.
  const json z = json::parse(
      run("waves " + kBox + " --loadcase LC --wavelength 50 --height 0 --crest 0 --heel 0 --json").out);
  EXPECT_EQ(z["crests"][0]["gm_m"].get<double>(), z["gm_still_water_m"].get<double>());
  EXPECT_EQ(run("waves " + kBox + " --loadcase LC --wavelength 50 --height 20").status, 2);
  EXPECT_EQ(run("waves " + kBox + " --loadcase LC --wavelength -5 --height 1").status, 2);
  EXPECT_EQ(run("waves " + kBox + " --loadcase LC --wavelength 50 --height 1 --profile square").status, 2);
  EXPECT_EQ(run("waves " + kBox + " --loadcase LC --wavelength 50 --height 1 --heel 95").status, 2);
}

TEST(Cli, RollMathieuAndRollWavesTakeTheExcitationFromTheWave) {
  // GM_m and GM_a are the mean and half range of `waves` at the crest positions k/N; the damage-derived
  // excitation is reported beside them.
  const CliRun m =
      run("roll mathieu " + kBox +
          " --loadcase LC --damage D1 --omega 1.6 --wavelength 50 --height 2.5 --crests 4 --json");
  ASSERT_EQ(m.status, 0) << m.err;
  const json j = json::parse(m.out);
  const json s = json::parse(
      run("waves " + kBox + " --loadcase LC --wavelength 50 --height 2.5 --crest 0:0.25:0.75 --heel 0 --json")
          .out);
  EXPECT_EQ(j["gm_source"], "wave");
  EXPECT_EQ(j["gm_m"].get<double>(), s["gm_mean_m"].get<double>());
  EXPECT_EQ(j["gm_amplitude_m"].get<double>(), s["gm_amplitude_m"].get<double>());
  // Crest or trough amidships (c = 0, 0.5): the closed form of docs/waves.md.
  EXPECT_NEAR(j["wave"]["crests"][0]["gm_m"].get<double>(), 2.5 + 1.25 * 1.25 / 20 + 400.0 / 60 - 6, 1e-5);
  EXPECT_NEAR(j["gamma"].get<double>(),
              j["alpha"].get<double>() * j["gm_amplitude_m"].get<double>() / j["gm_m"].get<double>(), 1e-15);
  EXPECT_NEAR(j["damage_excitation"]["gm_amplitude_m"].get<double>(), -0.680246913580246, 1e-9);
  for (const char* key :
       {"wavelength_m", "height_m", "gm_mean_m", "gm_amplitude_m", "gm_min_m", "gm_max_m", "crests", "hill"})
    EXPECT_TRUE(j["wave"].contains(key)) << key;
  // Without a wave the excitation is the damage's, as before.
  const json d =
      json::parse(run("roll mathieu " + kBox + " --loadcase LC --damage D1 --omega 1.6 --json").out);
  EXPECT_EQ(d["gm_source"], "damage");
  EXPECT_FALSE(d.contains("wave"));

  const std::string waves = "roll waves " + kBox +
                            " --loadcase LC --wavelength 50 --height 2.5 --crests 4 "
                            "--heel-step 5 --heel-extent 20 --periods 3 --samples 4";
  const CliRun w = run(waves + " --omega 1.2 --json");
  ASSERT_EQ(w.status, 0) << w.err;
  const json h = json::parse(w.out);
  EXPECT_EQ(h["history"].size(), 3u * 4 + 1);
  EXPECT_EQ(h["crests_run"], "aft");
  EXPECT_NEAR(h["encounter_period_s"].get<double>(), 2 * 3.14159265358979323846 / 1.2, 1e-12);
  // CSV on stdout without --json, one row per sample and a header.
  const CliRun csv = run(waves + " --omega 1.2");
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 3 * 4 + 2);
  EXPECT_EQ(csv.out.rfind("t_s,crest,phi_deg,rate_deg_s\n", 0), 0u);
  // Bad input: no encounter, both, a negative frequency or speed, a bad heading, two waves, a missing height.
  for (const std::string& bad : {waves, waves + " --omega 1 --speed-kn 5", waves + " --omega -1",
                                 waves + " --speed-kn -3", waves + " --omega 1 --heading beam",
                                 "roll waves " + kBox + " --loadcase LC --design-wave --height 2 --omega 1",
                                 "roll waves " + kBox + " --loadcase LC --wavelength 50 --omega 1"}) {
    const CliRun r = run(bad);
    EXPECT_EQ(r.status, 2) << bad << "\n" << r.err;
    EXPECT_NE(r.err.find("Fix:"), std::string::npos) << bad << "\n" << r.err;
  }
}

TEST(CliReliability, KnRefusesAnLcgOutsideTheHull) {
  // `kn --lcg 1e6` "converged" with drafts of −9·10⁶ m (issue #19, item 12).
  const CliRun r = run("kn " + kBox + " --displacements 10000 --heel 0 --lcg 1e6");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");  // nothing on stdout before the error
  EXPECT_NE(r.err.find("--lcg"), std::string::npos);
}

TEST(CliReliability, CountsNameTheFlagThatIsWrong) {
  // Issue #19, item 13: `--samples 0` and `--transient -5` were blamed on "periods/samples" or
  // "transient/count" together; each names its own flag now.
  for (const std::string args :
       {"roll simulate --samples 0", "roll simulate --periods -1", "roll poincare --count -1",
        "roll poincare --transient -5", "roll lyapunov --periods 0", "roll basin --periods 0"}) {
    const CliRun r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    const std::string flag = args.substr(args.find("--"), args.find(' ', args.find("--")) - args.find("--"));
    EXPECT_NE(r.err.find(flag), std::string::npos) << args << ": " << r.err;
  }
}

TEST(CliReliability, NumbersThatAreNotCountsSayWhatWasExpected) {
  // Issue #19, item 13: CLI11's bare "Could not convert: --threads = abc"; a count written 1e6 is a count.
  CliRun r = run("index " + kBox + " --threads abc");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--threads"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("'abc' is not a whole number"), std::string::npos) << r.err;
  r = run("roll poincare --count 2.5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'2.5' is not a whole number"), std::string::npos) << r.err;
  r = run("roll poincare --count 3e9");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("largest count"), std::string::npos) << r.err;
  r = run("index " + kBox + " --threads 1e0");
  EXPECT_EQ(r.status, 0) << r.err;
  r = run("hydrostatics " + kBox + " --draft five");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'five' is not a number"), std::string::npos) << r.err;
}

TEST(CliReliability, AbsurdShipNumbersBlameTheirKey) {
  // Issue #19, item 13: a displacement of 10³⁰⁸ t failed as "centre of gravity: ... must be finite" with no
  // file or key; B or Ls of 10³⁰⁸ m printed 309 digits or ran; a parametric Cb > 1 was blamed on lpp_m;
  // a count of 2·10⁹ in a file was "must be a whole number".
  const auto dir = ft::temp_dir("cli-ship-numbers");
  std::ifstream in(kBox);
  const std::string box((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto variant = [&](const std::string& name, const std::string& from, const std::string& to) {
    std::string text = box;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  CliRun r = run("loadcase " + variant("d.yaml", "displacement_t: 10250", "displacement_t: 1e308") +
                 " --loadcase LC");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("d.yaml:14 (key loadcases[0].displacement_t)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1e+308 t"), std::string::npos) << r.err;
  r = run("index " + variant("b.yaml", "breadth_m: 20\nhull", "breadth_m: 1e308\nhull"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("(key ship.breadth_m)"), std::string::npos) << r.err;
  r = run("index " + variant("l.yaml", "subdivision_length_m: 100", "subdivision_length_m: 1e308"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("(key ship.subdivision_length_m)"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 400u) << r.err;
  r = run("index " +
          variant("z.yaml", "zones_x_m: [0, 20, 40, 60, 80, 100]", "zones_x_m: [0, 20, 40, 60, 80, 1e300]"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("the zones span 1e+300 m but Ls is 100 m"), std::string::npos) << r.err;

  std::ofstream(dir / "p.yaml")
      << "ship: {name: p, breadth_m: 26}\nhull:\n  parametric: {lpp_m: 173, breadth_m: 26, "
         "depth_m: 15.7, draft_m: 6.5, cb: 1.2, cp: 0.604, cm: 0.929, cwp: 0.794, "
         "lcb_m: 78.73}\n";
  r = run("hydrostatics " + (dir / "p.yaml").string() + " --draft 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("(key hull.parametric.cb)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("got 1.2"), std::string::npos) << r.err;

  std::ofstream(dir / "w.yaml")
      << "ship: {name: w, breadth_m: 10}\nhull:\n  wigley: {length_m: 100, breadth_m: 10, "
         "draft_m: 6, depth_m: 10, stations: 2000000000}\n";
  r = run("hydrostatics " + (dir / "w.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("at most 10⁹"), std::string::npos) << r.err;
}

TEST(CliReliability, MeshHeadersAndPathsThatCannotBeMeshesAreRefused) {
  // Issue #19, item 7: a PLY header claiming 10⁹ vertices is refused before CGAL reserves for it (as an OFF
  // one is); a folder given as the mesh is "a directory", not a malformed mesh.
  const auto dir = ft::temp_dir("cli-mesh-headers");
  std::ofstream(dir / "h.ply")
      << "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty "
         "float y\nproperty float z\nelement face 1\nproperty list uchar int "
         "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::ofstream(dir / "ply.yaml") << "ship: {name: b, breadth_m: 1}\nhull:\n  mesh: h.ply\n";
  CliRun r = run("hydrostatics " + (dir / "ply.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("PLY header claims 1000000000 vertices"), std::string::npos) << r.err;
  // The fuzzer's first finding (tests/data/fuzz/off): a face with vertex number -3, which CGAL's scanner
  // converts to an unsigned integer (undefined behaviour), is refused naming its line.
  std::ofstream(dir / "neg.off") << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -3 2\n";
  std::ofstream(dir / "neg.yaml") << "ship: {name: b, breadth_m: 1}\nhull:\n  mesh: neg.off\n";
  r = run("hydrostatics " + (dir / "neg.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("neg.off:6"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vertex number '-3' is not a whole number from 0 to 2"), std::string::npos) << r.err;
  // The fuzzer's PLY finding (tests/data/fuzz/ply): a garbled header, which CGAL's parser read past.
  std::ofstream(dir / "garbled.ply")
      << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
         "y\nproperty float z\nelemeply\nend_header\n";
  std::ofstream(dir / "garbled.yaml") << "ship: {name: b, breadth_m: 1}\nhull:\n  mesh: garbled.ply\n";
  r = run("hydrostatics " + (dir / "garbled.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("garbled.ply:7"), std::string::npos) << r.err;
  std::filesystem::create_directories(dir / "folder.stl");
  std::ofstream(dir / "dir.yaml") << "ship: {name: b, breadth_m: 1}\nhull:\n  mesh: folder.stl\n";
  r = run("hydrostatics " + (dir / "dir.yaml").string() + " --draft 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("is a directory"), std::string::npos) << r.err;
}

TEST(Cli, CriteriaGiveEachCheckWithValueLimitAndVerdict) {
  // `floodline criteria` (issue #18): the JSON keys outside scripts read, and the box's closed form.
  CliRun r = run("criteria " + kBox + " --loadcase LC --speed-kn 18.5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_EQ(j["criteria"].size(), 2u);
  const json& pl = j["criteria"][0];
  EXPECT_EQ(pl["failure_mode"], "pure_loss_of_stability");
  EXPECT_EQ(pl["level"], 1);
  EXPECT_EQ(pl["method"], "waterplane_inertia");
  EXPECT_NEAR(pl["value"].get<double>(), 2.5 + 400.0 / 60.0 - 6.0, 1e-9);
  EXPECT_EQ(pl["limit"], 0.05);
  EXPECT_EQ(pl["vulnerable"], false);
  EXPECT_EQ(pl["applies"], true);  // 18.5 kn on 100 m: Fn 0.304
  const json& pr = j["criteria"][1];
  EXPECT_EQ(pr["failure_mode"], "parametric_rolling");
  EXPECT_NEAR(pr["value"].get<double>(), 0.0, 1e-9);
  EXPECT_EQ(pr["wave"]["crests"].size(), 10u);
  r = run("criteria " + kBox + " --loadcase LC --speed-kn -3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--speed-kn"), std::string::npos) << r.err;
  r = run("criteria " + kBox + " --loadcase LC");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Parametric rolling (level 1, MSC.1/Circ.1627 2.4.2)"), std::string::npos) << r.out;
}

TEST(Cli, FloodNamesTheImmersionLimitsUnderEachStage) {
  // The cross-flooding barge heels 6.86° to port before the duct fills the other wing: the water stands at
  // about 6.45 m at the port deck edge amidships, 6.20 m at 25 % of the water, 5.96 m at 50 % and 5.49 m at
  // the end. An every-stage limit there at 6.0 m (7-2.5.3) is under the first two stages; a final-stage one
  // at 5.45 m (7-2.5.2.2) counts at the end only, though the earlier stages cover it too.
  const std::string ship = write_ship(
      "limits.yaml", file_with(kCross, "subdivision:\n",
                               "subdivision:\n"
                               "  immersion_limits:\n"
                               "    - {name: escape hatch, stages: every, points_m: [[50, 10, 6.0]]}\n"
                               "    - {name: route, stages: final, points_m: [[50, 10, 5.45]]}\n"));
  const CliRun r = run("flood " + ship + " --loadcase LC --case DS --time 300 --dt 1 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json doc = json::parse(r.out);
  const json& stages = doc["stages"];
  ASSERT_EQ(stages.size(), 5u);
  const json expected[5] = {{"escape hatch"}, {"escape hatch"}, json::array(), json::array(), {"route"}};
  for (std::size_t k = 0; k < 5; ++k) EXPECT_EQ(stages[k]["immersion_limits_under"], expected[k]) << k;
  const CliRun table = run("flood " + ship + " --loadcase LC --case DS --time 300 --dt 1");
  EXPECT_NE(table.out.find("25 % of the final water: escape hatch"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("end of the run: route"), std::string::npos) << table.out;
  // Without limits the key is not written.
  const json plain =
      json::parse(run("flood " + kCross + " --loadcase LC --case DS --time 300 --dt 1 --json").out);
  EXPECT_FALSE(plain["stages"][0].contains("immersion_limits_under"));
}

TEST(Cli, CasesOnBothSidesWhereAnOpeningHasNoMirror) {
  // The box barge's one compartment spans the centreline, so one side stands for both; a vent on the port
  // side alone tells the sides apart, and `cases` says so as `index` does.
  const std::string ship = write_ship(
      "vent.yaml", file_with(kBox, "subdivision:\n",
                             "openings:\n  - {name: vent, position_m: [50, 9, 9.5], kind: unprotected}\n"
                             "subdivision:\n"));
  const json plain = json::parse(run("cases " + kBox + " --json").out);
  const CliRun r = run("cases " + ship + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["cases"].size(), 2 * plain["cases"].size());
  EXPECT_NEAR(j["sum_p"].get<double>(), 2.0, 1e-12);  // each side's cases sum to 1, averaged in the index
  EXPECT_NE(r.err.find("warning: the compartments mirror each other about the centreline but opening vent"),
            std::string::npos)
      << r.err;
  const CliRun idx = run("index " + ship);
  EXPECT_NE(idx.err.find("opening vent has no mirror image"), std::string::npos) << idx.err;
}

TEST(Cli, DamageTellsWhereTheDeckEdgeIsUnderWater) {
  // The box barge flooded over its aft 20 m trims by the stern until its deck aft is under water. It still
  // survives: the hull counts as watertight up to its deck. The case's JSON has the deck edge's least
  // freeboard (negative: how deep) and where it is under; the table says so under it, naming the case (and
  // `flood` under its final stage); the CSV has the freeboard as its last column. The midship case of the
  // example keeps its deck dry: D − T.
  const std::string path =
      write_ship("aft.yaml", file_with(kBox, "box: {x_m: [40, 60], y_m: [-10, 10], z_m: [0, 10]}",
                                       "box: {x_m: [0, 20], y_m: [-10, 10], z_m: [0, 10]}"));
  const CliRun r = run("damage " + path + " --loadcase LC --all --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json c = json::parse(r.out)["cases"][0];
  EXPECT_EQ(c["status"], "survives");
  const double aft = c["draft_aft_m"].get<double>();
  ASSERT_GT(aft, 10.0);
  const double theta = std::atan(c["trim_m"].get<double>() / 100.0);
  EXPECT_NEAR(c["deck_freeboard_m"].get<double>(), (10.0 - aft) * std::cos(theta), 1e-9);
  EXPECT_EQ(c["deck_immersed_x_m"], json({0.0, 0.0}));
  const CliRun text = run("damage " + path + " --loadcase LC --all");
  ASSERT_EQ(text.status, 0) << text.err;
  char note[96], field[48];
  std::snprintf(note, sizeof note, "\nD1: the deck edge is under water from x = 0.0 to 0.0 m, %.2f m deep",
                -c["deck_freeboard_m"].get<double>());
  EXPECT_NE(text.out.find(note), std::string::npos) << text.out;
  const CliRun csv = run("damage " + path + " --loadcase LC --all --csv");
  std::snprintf(field, sizeof field, ",%.10g\n", c["deck_freeboard_m"].get<double>());
  EXPECT_NE(csv.out.find(field), std::string::npos) << csv.out;
  const CliRun flood = run("flood " + path + " --loadcase LC --case D1");  // its final stage: the same note
  ASSERT_EQ(flood.status, 0) << flood.err;
  EXPECT_NE(flood.out.find(std::string("\nfinal: ") + (note + 5)), std::string::npos) << flood.out;

  const CliRun dry = run("damage " + kBox + " --loadcase LC --all --json");
  const json d = json::parse(dry.out)["cases"][0];
  EXPECT_NEAR(d["deck_freeboard_m"].get<double>(), 10.0 - d["draft_m"].get<double>(), 1e-9);
  EXPECT_TRUE(d["deck_immersed_x_m"].is_null());
  EXPECT_EQ(run("damage " + kBox + " --loadcase LC --all").out.find("deck edge"), std::string::npos);
}

TEST(Cli, IndexCountsTheCasesThatCountWithTheirDeckUnderWater) {
  // Four 25 m holds in the box at T = 4 m: an end hold flooded puts the deck at that end under water with s
  // > 0. Each case's JSON has its deck freeboard; the note under the table counts the cases with s > 0 and a
  // negative one and names the deepest, as the JSON has them.
  const std::string path = write_ship(
      "four.yaml",
      "ship: {name: four holds, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
      "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
      "compartments:\n"
      "  - {name: H1, box: {x_m: [0, 25], y_m: [-10, 10], z_m: [0, 10]}, permeability: 1}\n"
      "  - {name: H2, box: {x_m: [25, 50], y_m: [-10, 10], z_m: [0, 10]}, permeability: 1}\n"
      "  - {name: H3, box: {x_m: [50, 75], y_m: [-10, 10], z_m: [0, 10]}, permeability: 1}\n"
      "  - {name: H4, box: {x_m: [75, 100], y_m: [-10, 10], z_m: [0, 10]}, permeability: 1}\n"
      "loadcases:\n  - {name: LC, displacement_t: 8200, lcg_m: 50, tcg_m: 0, vcg_m: 5}\n"
      "subdivision:\n  zones_x_m: [0, 25, 50, 75, 100]\n  initial_conditions: {ds: LC, dp: LC, dl: LC}\n");
  const CliRun r = run("index " + path + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  int under = 0;
  double deepest = 0.0;
  const json doc = json::parse(r.out);
  for (const json& c : doc["cases"]) {
    ASSERT_TRUE(c.contains("deck_freeboard_m"));
    if (c["deck_freeboard_m"].is_null() || c["s"].get<double>() <= 0.0) continue;
    const double fb = c["deck_freeboard_m"].get<double>();
    if (fb < 0.0) {
      ++under;
      deepest = std::max(deepest, -fb);
    }
  }
  ASSERT_GT(under, 0);
  const CliRun text = run("index " + path);
  ASSERT_EQ(text.status, 0) << text.err;
  char note[128];
  std::snprintf(note, sizeof note,
                "\n%d cases with s > 0 have the deck edge under water at the final equilibrium "
                "(deepest %.2f m: ",
                under, deepest);
  EXPECT_NE(text.out.find(note), std::string::npos) << text.out;
  EXPECT_EQ(run("index " + kBox).out.find("deck edge"), std::string::npos);  // the midship hold keeps it dry
}
