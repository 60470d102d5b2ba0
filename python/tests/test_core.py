"""Hulls, ships, hydrostatics, equilibrium, GZ, KN, damage, cases, index, GM table, intact criteria: every
binding called, and its numbers equal to the command line's bit for bit (the same library)."""
import math

import numpy as np
import pytest

import floodline
from conftest import cli, path


def test_ship_and_its_parts(cargo):
    assert cargo.name == "cargo ship (example)"
    assert cargo.loadcases == ["DS", "DP", "DL"]
    assert set(cargo.damage_cases) == {"ER", "WING7", "HOLD7"}
    assert cargo.damage_cases["ER"] == ["ER2", "ER3"]
    names = [c["name"] for c in cargo.compartments]
    assert "H7" in names and len(names) == 61
    c = next(c for c in cargo.compartments if c["name"] == "H7")
    assert c["x_m"] == (72.0, 84.0) and c["type"] == "dry_cargo" and c["volume_m3"] > 0
    assert "Ship(name='cargo ship (example)'" in repr(cargo)
    assert isinstance(cargo.hull, floodline.Hull) and cargo.hull.triangles > 1000


def test_hydrostatics_equal_the_command_line(cargo):
    h = floodline.hydrostatics(cargo, draft_m=7.5, heel_deg=2.0, trim_m=0.3)
    doc = cli("hydrostatics", path("examples/cargo-ship/ship.yaml"), "--draft", 7.5, "--heel", 2, "--trim", 0.3)
    ref = doc["hydrostatics"][0]
    assert h.to_dict() == ref
    assert h.kmt_m == ref["kmt_m"] and h.displacement_t == ref["displacement_t"]
    assert "Hydrostatics(draft_m=7.5" in repr(h)
    table = floodline.hydrostatics(cargo, np.array([5.0, 6.0, 7.0]))
    assert len(table) == 3 and table.kmt_m.shape == (3,)
    ref = cli("hydrostatics", path("examples/cargo-ship/ship.yaml"), "--drafts", "5:1:7")["hydrostatics"]
    assert table.to_dict() == ref
    assert list(table.to_dataframe()["draft_m"]) == [5.0, 6.0, 7.0]


def test_equilibrium_and_gz_equal_the_command_line(cargo):
    e = floodline.equilibrium(cargo, "DS")
    ref = cli("loadcase", path("examples/cargo-ship/ship.yaml"), "--loadcase", "DS")["equilibrium"]
    assert {k: ref[k] for k in e.to_dict()} == e.to_dict() and e.gm_solid_m == ref["gm_solid_m"]
    assert e.gm_m == ref["gm_m"] and e.status == "converged"
    g = floodline.gz_curve(cargo, "DS", np.arange(0, 61, 5))
    ref = cli("gz", path("examples/cargo-ship/ship.yaml"), "--loadcase", "DS", "--heel", "0:5:60")
    assert [p["gz_m"] for p in ref["gz"]] == list(g.gz_m)
    assert g.gz_max_m == ref["gz_max_m"] and g.heel_at_gz_max_deg == ref["heel_at_gz_max_deg"]
    df = g.to_dataframe()
    assert list(df.columns) == ["heel_deg", "gz_m", "status"] and len(df) == 13
    # After damage: from the damaged equilibrium, as `gz --damage`.
    d = floodline.gz_curve(cargo, "DS", np.arange(0, 41, 2), damage="HOLD7")
    ref = cli("gz", path("examples/cargo-ship/ship.yaml"), "--loadcase", "DS", "--damage", "HOLD7", "--heel",
              "0:2:40")
    assert [p["gz_m"] for p in ref["gz"]] == list(d.gz_m)
    assert d.status == "survives"


def test_kn_equals_the_command_line(cargo):
    k = floodline.kn(cargo, [20000.0, 30000.0], np.arange(0, 91, 10))
    ref = cli("kn", path("examples/cargo-ship/ship.yaml"), "--displacements", "20000:10000:30000", "--heel",
              "0:10:90")["cross_curves"]
    assert k.shape == (2, 10)
    for i, row in enumerate(ref):
        assert [p["kn_m"] for p in row["kn"]] == list(k[i])


def test_damage_cases_index_and_gm_table_equal_the_command_line(cargo):
    ship = path("examples/cargo-ship/ship.yaml")
    d = floodline.damage(cargo, "DS", "HOLD7")
    assert d.to_dict() == cli("damage", ship, "--loadcase", "DS", "--case", "HOLD7")["cases"][0]
    assert d.status == "survives" and len(d.to_dataframe()) == len(d.gz)
    a = floodline.damage(cargo, "DS", "HOLD7", method="added_weight")
    assert a.to_dict() == cli("damage", ship, "--loadcase", "DS", "--case", "HOLD7", "--method",
                              "added-weight")["cases"][0]
    assert floodline.cases(cargo) == cli("cases", ship)["cases"]
    r = floodline.index(cargo)
    assert r.to_dict() == cli("index", ship)
    assert r.attained_index == r["attained_index"] and r.passes in (True, False)
    assert len(r.to_dataframe()) == len(r.cases)
    assert "IndexResult(attained_index=" in repr(r)
    full = floodline.index(cargo, full_curves=True)
    assert full.to_dict() == cli("index", ship, "--full-curves")
    assert full.attained_index == r.attained_index
    assert any(c["gz_stopped_at_targets"] for c in r.cases)
    assert not any(c["gz_stopped_at_targets"] for c in full.cases)
    # The same s; a stopped curve's figures are lower bounds, to the GZ solver's tolerance (its lever
    # tolerance 1e-10 per metre of Lpp, 1.7e-8 m: a stopped curve's GZmax point is converged with its tanks'
    # levels started from another point of the curve than in full).
    for a, b in zip(r.cases, full.cases):
        assert a["s"] == b["s"]
        if a["gz_max_m"] is not None:
            assert a["gz_max_m"] <= b["gz_max_m"] + 173 * 1e-10 and a["range_deg"] <= b["range_deg"]
    t = floodline.gm_table(cargo)
    ref = cli("gm-table", ship)
    del ref["ship"], ref["warnings"], ref["mesh_repair"]
    assert t.to_dict() == ref
    assert t.gm_m.shape == (3, 3) and list(t.to_dataframe().columns)[:2] == ["damage_case", "compartment"]


def test_intact_equals_the_command_line(cargo):
    c = floodline.intact(cargo, "DS")
    ref = cli("intact", path("examples/cargo-ship/ship.yaml"), "--loadcase", "DS")
    assert c.to_dict() == ref
    assert c.weather["passes"] is True and len(c.to_dataframe()) == 6


def test_hull_from_arrays(cargo):
    # The cargo ship's offsets CSV as arrays gives the same hull as the ship file: the same numbers.
    data = np.loadtxt(path("examples/cargo-ship/hull.csv"), delimiter=",", skiprows=2)
    h = floodline.Hull.from_offsets(data[:, 0], data[:, 1], data[:, 2], lpp_m=173)
    assert h.triangles == cargo.hull.triangles
    assert floodline.hydrostatics(h, 7.5).to_dict() == floodline.hydrostatics(cargo, 7.5).to_dict()
    # A mesh from numpy arrays: the box's own vertices and faces give its hydrostatics back.
    b = floodline.Hull.box(100, 20, 10)
    m = floodline.Hull.from_mesh(b.vertices, b.faces, lpp_m=100)
    x, y = floodline.hydrostatics(m, 5.0), floodline.hydrostatics(b, 5.0)
    assert x.displacement_t == pytest.approx(1.025 * 100 * 20 * 5, rel=1e-12)
    assert x.kmt_m == pytest.approx(y.kmt_m, rel=1e-12)
    w = floodline.Hull.wigley(stations=41, waterlines=21)
    assert w.length_m == 100 and floodline.hydrostatics(w, 6.25).cb == pytest.approx(4 / 9, rel=5e-3)


def test_wrong_shapes_and_dtypes_are_clear_value_errors():
    b = floodline.Hull.box(10, 2, 1)
    with pytest.raises(ValueError, match=r"vertices: expected a float array of shape \(n, 3\)"):
        floodline.Hull.from_mesh(np.zeros((4, 2)), b.faces)
    with pytest.raises(ValueError, match="faces: expected an integer array"):
        floodline.Hull.from_mesh(b.vertices, b.faces.astype(float))
    with pytest.raises(ValueError, match="outside"):
        floodline.Hull.from_mesh(b.vertices, b.faces + 100)
    with pytest.raises(ValueError, match="1-D"):
        floodline.kn(b, np.ones((2, 2)), [0, 10])
    with pytest.raises(ValueError, match="finite"):
        floodline.kn(b, [float("nan")], [0])
    with pytest.raises(ValueError, match="numbers"):
        floodline.kn(b, ["a"], [0])
    with pytest.raises(floodline.InputError):  # an open mesh: CGAL's validation, as for a file
        floodline.Hull.from_mesh(b.vertices, b.faces[:-1])


def test_input_errors_carry_the_command_line_message(tmp_path, cargo):
    bad = tmp_path / "bad.yaml"
    bad.write_text(open(path("examples/box-barge/ship.yaml")).read().replace("vcg_m: 6", "vcg_m: six"))
    with pytest.raises(floodline.InputError) as e:
        floodline.load_ship(str(bad))
    assert isinstance(e.value, ValueError)
    assert "bad.yaml:" in str(e.value) and "vcg_m" in str(e.value) and "Fix:" in str(e.value)
    with pytest.raises(floodline.InputError, match="NOPE"):
        floodline.equilibrium(cargo, "NOPE")


def test_a_ship_that_sinks_is_a_status_not_an_exception():
    ship = floodline.load_ship(path("tests/data/report/capsizing-barge.yaml"))
    for case in ship.damage_cases:
        for lc in ship.loadcases:
            r = floodline.damage(ship, lc, case)
            assert isinstance(r.status, str)
    statuses = {floodline.damage(ship, lc, c).status for c in ship.damage_cases for lc in ship.loadcases}
    assert statuses & {"sinks", "capsizes", "no_positive_stability"}


def test_variants_write_back_and_reproduce_the_index(tmp_path, cargo):
    p = floodline.transverse_bulkhead("bhd84", x_m=84, range_m=(78, 90))
    v = cargo.with_planes([p], [81.0])
    assert next(c for c in v.compartments if c["name"] == "H7")["x_m"] == (72.0, 81.0)
    out = tmp_path / "variant.yaml"
    v.write(str(out))
    again = floodline.load_ship(str(out))
    assert floodline.index(again).attained_index == floodline.index(v).attained_index
    # Tank fills: a copy with the tank at the new fill; the load case's totals kept.
    t = cargo.with_tank_fill("DP", "DBP5", fraction=0.9)
    assert floodline.equilibrium(t, "DP").displacement_t == pytest.approx(
        floodline.equilibrium(cargo, "DP").displacement_t, rel=1e-12)
    with pytest.raises(ValueError):
        cargo.with_tank_fill("DP", "DBP5")
    with pytest.raises(floodline.InputError):
        cargo.with_tank_fill("DP", "DBP5", fraction=1.5)
    t.write(str(tmp_path / "tank.yaml"))
    assert floodline.equilibrium(floodline.load_ship(str(tmp_path / "tank.yaml")), "DP").gm_m == \
        floodline.equilibrium(t, "DP").gm_m


def test_every_remaining_binding_answers(cargo):
    assert cargo.source_path.endswith("ship.yaml") and isinstance(cargo.warnings, list)
    assert cargo.openings == []
    weather = floodline.load_ship(path("tests/data/weather/box.yaml"))
    assert weather.openings[0]["name"] == "VENT" and weather.openings[0]["kind"] == "unprotected"
    # GZ of a bare hull with a mass: the wall-sided box's closed form GZ = sin φ (GM + ½ BM tan² φ).
    b = floodline.Hull.box(100, 16, 10)
    g = floodline.gz_curve(b, heels_deg=[0, 10, 20, 30], displacement_t=8200, centre_of_gravity_m=(50, 0, 6))
    bm, gm = 256 / 60, 2.5 + 256 / 60 - 6
    for h, z in zip(g.heel_deg, g.gz_m):
        p = math.radians(h)
        assert z == pytest.approx(math.sin(p) * (gm + 0.5 * bm * math.tan(p) ** 2), abs=1e-9)
    assert g.equilibrium is None and g.to_dict()["gz"][1]["heel_deg"] == 10.0
    with pytest.raises(ValueError):
        floodline.gz_curve(b, heels_deg=[0, 10])
    doc = floodline.index.__doc__
    assert "attained index" in doc and "Ctrl-C" in doc and "progress" in doc
    assert "numpy" in floodline.__doc__


def test_loadcase_equals_the_command_line(cargo):
    lc = floodline.loadcase(cargo, "DP")
    ref = cli("loadcase", path("examples/cargo-ship/ship.yaml"), "--loadcase", "DP")
    assert lc.to_dict() == {"loadcase": ref["loadcase"], "equilibrium": ref["equilibrium"]}
    assert len(lc.to_dataframe()) == 8 and "LoadCase(name='DP'" in repr(lc)


def test_a_ship_standing_on_end_has_no_draft_or_trim(tmp_path):
    # The box barge with its forward 40 % open to the sea balances only past standing on its bow: a capsize,
    # whose drafts and trim are None (a trim in metres past 90° would read as the opposite trim), as on the
    # command line.
    ship = tmp_path / "bow.yaml"
    ship.write_text(
        "ship: {name: bow barge, type: cargo, subdivision_length_m: 100, breadth_m: 20}\n"
        "hull:\n  box: {length_m: 100, breadth_m: 20, depth_m: 10}\n"
        "compartments:\n"
        "  - {name: F, box: {x_m: [60, 100], y_m: [-10, 10], z_m: [0, 10]}, permeability: 0.95}\n"
        "loadcases:\n  - {name: LC, displacement_t: 10250, lcg_m: 50, tcg_m: 0, vcg_m: 6}\n"
        "damage_cases:\n  - {name: D1, compartments: [F]}\n")
    d = floodline.damage(floodline.load_ship(str(ship)), "LC", "D1")
    assert d.status == "capsizes" and "founders by the head" in d.message
    assert d.draft_m is None and d.trim_m is None and d.draft_aft_m is None and d.gm_m < 0
    assert d.to_dict() == cli("damage", str(ship), "--loadcase", "LC", "--case", "D1")["cases"][0]


def test_immersion_limits_are_read_and_count_in_the_index(tmp_path):
    # The cargo ship with its deck edges as a final-stage limit (SOLAS II-1/7-2.5.2.2): the same limits in
    # Python as in the file, and the index of the ship file, with those cases at s = 0.
    text = open(path("examples", "cargo-ship", "ship.yaml")).read().replace(
        "  initial_conditions: {ds: DS, dp: DP, dl: DL}\n",
        "  initial_conditions: {ds: DS, dp: DP, dl: DL}\n"
        "  immersion_limits:\n"
        "    - {name: deck edge, stages: final, points_m: [[12, 13, 16], [12, -13, 16], [160, 13, 16], [160, -13, 16]]}\n")
    ship_file = tmp_path / "ship.yaml"
    ship_file.write_text(text)
    (tmp_path / "hull.csv").write_text(open(path("examples", "cargo-ship", "hull.csv")).read())
    ship = floodline.load_ship(str(ship_file))
    assert ship.immersion_limits == [{"name": "deck edge", "stages": "final",
                                      "points_m": [(12.0, 13.0, 16.0), (12.0, -13.0, 16.0),
                                                   (160.0, 13.0, 16.0), (160.0, -13.0, 16.0)]}]
    assert floodline.load_ship(path("examples", "cargo-ship", "ship.yaml")).immersion_limits == []
    index = floodline.index(ship)
    assert index.attained_index == cli("index", ship_file)["attained_index"]
    assert index.attained_index < floodline.index(floodline.load_ship(path("examples", "cargo-ship", "ship.yaml"))).attained_index
