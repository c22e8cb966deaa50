"""The Python module against the CLI: same datasets, matches, vectors and field rows.

Run by ctest (python_module) with PYTHONPATH at the built module and HOMINGLAB_CLI at the
built hominglab-cli; pytest -q tests/python does the same by hand with those two set.
"""
import _thread
import csv
import json
import os
import subprocess
import threading
import time

import numpy as np
import pytest

import hominglab as hl

ROOT = os.environ.get("HOMINGLAB_SOURCE_ROOT", os.path.join(os.path.dirname(__file__), "..", ".."))
LAB = os.path.join(ROOT, "datasets", "lab-stereo")
ROOM = os.path.join(ROOT, "datasets", "room-panorama")
CLI = os.environ.get("HOMINGLAB_CLI", "hominglab-cli")


def cli(*args):
    p = subprocess.run([CLI, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                       env=dict(os.environ, XDG_CACHE_HOME=os.environ.get("TMPDIR", "/tmp")))
    assert p.returncode == 0, p.stderr
    return p.stdout


@pytest.fixture(scope="module")
def lab():
    return hl.load_dataset(LAB)


def test_version_is_the_programs():
    assert cli("--version").strip() == f"hominglab-cli {hl.__version__}"


def test_dataset_snapshots_sensors_and_views(lab):
    assert len(lab) == 11 and lab.format == "native" and lab.grid["nx"] == 3
    ids = [s.id for s in lab.snapshots]
    assert ids[0] == "home" and "g_0_0" in ids
    home = lab.snapshot("home")
    assert home.ground_truth["x_m"] == pytest.approx(0.0) and home.imu["roll_deg"] == pytest.approx(0.0)
    assert home.sonar_m.shape == (len(home.sonar_m),) and np.all(home.sonar_m > 0)
    info = json.loads(cli("info", LAB, "--json", "--table", "--quick"))
    for row, s in zip(info["table"], lab.snapshots):
        assert row["id"] == s.id and row["x_m"] == pytest.approx(s.ground_truth["x_m"])
    (view,) = lab.views("g_0_0")
    assert view["image"].dtype == np.uint8 and view["image"].shape == (120, 800, 3)
    assert view["depth"].dtype == np.float32 and view["depth"].shape == (120, 800)
    assert view["depth"].max() > 0.5


def test_errors_are_python_exceptions_with_the_same_messages(lab, tmp_path):
    with pytest.raises(KeyError, match="no snapshot 'nowhere'"):
        lab.snapshot("nowhere")
    with pytest.raises(ValueError, match="unknown load option 'spacing'.*spacing_m"):
        hl.load_dataset(LAB, spacing=1)
    (tmp_path / "dataset.yaml").write_text("format: hominglab\nversion: 99\n")
    with pytest.raises(hl.DatasetError, match="dataset.yaml"):
        hl.load_dataset(str(tmp_path))
    assert issubclass(hl.DatasetError, ValueError)
    with pytest.raises(ValueError, match="unknown homing method 'sonar-only'"):
        hl.home_vector(lab, "home", "g_0_0", method="sonar-only")
    with pytest.raises(ValueError, match="unknown option 'match.ratoi'"):
        hl.match(lab, "home", "g_0_0", options={"match.ratoi": 0.8})


def test_method_names_are_the_method_table():
    table = [line.split()[0] for line in cli("methods").splitlines() if line and not line.startswith(" ")]
    assert hl.method_names() == table


def test_match_arrays_agree_with_the_cli(lab):
    m = hl.match(lab, "home", "g_0_0")
    n = len(m["status"])
    assert m["home_px"].shape == (n, 2) and m["bearings_deg"].shape == (n, 2) and m["home_xyz_m"].shape == (n, 3)
    assert m["kept"] == m["status"].count("kept")
    j = json.loads(cli("match", LAB, "--home", "home", "--current", "g_0_0", "--no-cache", "--json"))
    assert m["kept"] == j["kept"] and n == len(j["matches"]) and m["home_features"] == j["home_features"]
    kept = [i for i, s in enumerate(m["status"]) if s == "kept"]
    assert np.all(np.isfinite(m["home_xyz_m"][kept]))  # lab-stereo has depth everywhere it matches
    assert np.all(np.abs(m["bearings_deg"]) <= 180)


def test_options_by_dict_and_keyword_are_the_same_and_change_the_result(lab):
    default = hl.match(lab, "home", "g_0_0")["kept"]
    by_dict = hl.match(lab, "home", "g_0_0", options={"match.ratio": 0.9, "match.geometric": "none"})["kept"]
    by_kw = hl.match(lab, "home", "g_0_0", match__ratio=0.9, match__geometric="none")["kept"]
    assert by_dict == by_kw and by_dict > default
    j = json.loads(cli("match", LAB, "--home", "home", "--current", "g_0_0", "--no-cache", "--json",
                       "--ratio", "0.9", "--geometric", "none"))
    assert by_kw == j["kept"]


def test_home_vector_equals_the_clis(lab):
    j = json.loads(cli("home", LAB, "--home", "home", "--current", "g_0_0", "--method", "rigid,alv", "--no-cache",
                       "--preset", "table-4.1", "--json"))
    for row in j["methods"]:
        v = hl.home_vector(lab, "home", "g_0_0", method=row["method"], preset="table-4.1")
        assert v.status == row["status"] == "ok"
        assert v.direction_deg == pytest.approx(row["direction_deg"], abs=1e-9)
        assert v.used == row["used"]
        assert v.errors["direction_deg"] == pytest.approx(row["error"]["direction_deg"], abs=1e-9)
        if row["distance_m"] is None:
            assert v.distance_m is None
        else:
            assert v.distance_m == pytest.approx(row["distance_m"], abs=1e-9)


def test_whole_image_methods_equal_the_clis():
    room = hl.load_dataset(ROOM, compass_from_truth=True)
    j = json.loads(cli("home", ROOM, "--home", "g_4_8", "--current", "g_1_2", "--method",
                       "ridf,did,mfdid,minwarping", "--compass-from-truth", "--no-cache", "--json"))
    for row in j["methods"]:
        v = hl.home_vector(room, "g_4_8", "g_1_2", method=row["method"])
        assert v.status == row["status"] == "ok"
        assert v.heading_change_deg == pytest.approx(row["heading_change_deg"], abs=1e-9)
        if row["method"] == "ridf":  # a visual compass: no direction
            assert np.isnan(v.direction_deg) and row["direction_deg"] is None
        else:
            assert v.direction_deg == pytest.approx(row["direction_deg"], abs=1e-9)
            assert v.errors["direction_deg"] == pytest.approx(row["error"]["direction_deg"], abs=1e-9)
    # did and mfdid aligned by the compass taken from ground truth: the heading change is the true one.
    assert j["methods"][1]["error"]["heading_change_deg"] == pytest.approx(0.0, abs=1e-9)
    assert j["methods"][2]["error"]["heading_change_deg"] == pytest.approx(0.0, abs=1e-9)


def test_route_following_is_the_clis(tmp_path):
    # Closed loop in a world: the same run as `route --world`.
    args = dict(world="field", waypoints=[(-2, -2), (1, -2)], start=(-2, -1.85, -30), view_size="180x40")
    r = hl.route(**args, world__threads=2)
    out = tmp_path / "run"
    cli("route", "--world", "field", "--waypoints", "-2,-2;1,-2", "--start", "-2,-1.85,-30", "--view-size", "180x40",
        "--threads", "2", "--out", str(out))
    with open(out / "run.json") as f:
        want = json.load(f)
    assert r["stop_reason"] == want["stop_reason"] == "end-reached"
    assert r["steps"] == want["steps"] == len(r["trajectory"])
    assert r["mean_route_distance_m"] == pytest.approx(want["mean_route_distance_m"], abs=1e-12)
    assert r["trajectory"].shape[1] == 4
    # A simulated route dataset: each snapshot against the others, as `route DATASET`.
    ds_dir = tmp_path / "route-ds"
    cli("simulate", "--world", "field", "--views", "pano", "--pano-size", "180x40", "--route", "-2,-2,0",
        "--route", "1,-2,0", "--out", str(ds_dir), "--quiet")
    recall = hl.route(dataset=hl.load_dataset(str(ds_dir)), rotate_queries=True, seed=4)
    want = json.loads(cli("route", str(ds_dir), "--rotate-queries", "--seed", "4", "--json"))
    assert recall == want
    assert recall["queries"] == "leave-one-out" and len(recall["results"]) >= 2
    with pytest.raises(ValueError, match="route"):
        hl.route(world="field", waypoints=[(0, 0)])


def test_field_rows_are_the_clis(lab, tmp_path):
    rows = hl.field(lab, home="home", methods=["alv", "rigid"])
    out = tmp_path / "field.csv"
    cli("field", LAB, "--home", "home", "--method", "alv,rigid", "--no-cache", "--quiet", "--out", str(out))
    with open(out) as f:
        want = list(csv.DictReader(f))
    assert len(rows) == len(want) == 16
    for r, w in zip(rows, want):
        assert (r["current"], r["method"], r["status"]) == (w["current"], w["method"], w["status"])
        assert r["direction_deg"] == pytest.approx(float(w["direction_deg"]), abs=1e-3)
        assert r["error_deg"] == pytest.approx(float(w["error_deg"]), abs=1e-3)
    aae = np.mean([r["error_deg"] for r in rows if r["method"] == "alv"])
    assert 0 < aae < 90


def test_long_work_releases_the_gil():
    room = hl.load_dataset(ROOM)
    ticks = 0
    done = threading.Event()

    def work():
        hl.field(room, home="g_4_8", methods=["alv"], threads=1)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    while t.is_alive():  # not done.is_set(): an exception in work() would spin forever
        ticks += 1
        time.sleep(0.01)
    t.join()
    assert done.is_set()
    assert ticks > 20  # this thread kept running Python while the field was computed


def test_ctrl_c_cancels_long_work():
    room = hl.load_dataset(ROOM)
    threading.Timer(0.5, _thread.interrupt_main).start()
    t0 = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        hl.field(room, home="g_4_8", threads=1)  # every method over 169 cells: far longer than 0.5 s
    assert time.monotonic() - t0 < 10


def test_playback_in_a_world_is_the_clis(tmp_path):
    run = hl.playback(world="lab", home=(0, 0, 0), start=(1.2, 0.6, 180), method="alv", view="pano",
                      playback__max_steps=6)
    out = tmp_path / "run"
    j = json.loads(cli("playback", "--world", "lab", "--home", "0,0,0", "--start", "1.2,0.6,180", "--method", "alv",
                       "--view", "pano", "--set", "playback.max_steps=6", "--no-cache", "--json", "--out", str(out)))
    assert run["stop_reason"] == j["stop_reason"] and run["steps"] == j["steps"]
    assert run["final_error_m"] == pytest.approx(j["final_error_m"], abs=1e-6)
    t = run["trajectory"]
    assert t.shape == (run["steps"], 4)
    assert t[0, 0] == pytest.approx(1.2) and t[0, 1] == pytest.approx(0.6)


def test_playback_on_a_grid_and_its_errors(lab):
    run = hl.playback(dataset=lab, home="home", start="g_0_0", method="rigid", playback__max_steps=4)
    assert run["steps"] >= 1 and run["trajectory"][0, 0] == pytest.approx(lab.snapshot("g_0_0").ground_truth["x_m"])
    with pytest.raises(ValueError, match="give a world .* or a dataset"):
        hl.playback(home=(0, 0), start=(1, 0))
    with pytest.raises(ValueError, match="a pose is"):
        hl.playback(world="lab", home=(0,), start=(1, 0))
    with pytest.raises(ValueError, match="unknown option 'playback.max_stepz'"):
        hl.playback(world="lab", home=(0, 0), start=(1, 0), playback__max_stepz=3)


def test_the_readmes_analysis_script_runs(tmp_path, capsys, monkeypatch):
    text = open(os.path.join(ROOT, "README.md")).read()
    start = text.index("A field's average angular error per method")
    block = text[text.index("```python\n", start) + 10:text.index("```", text.index("```python\n", start) + 10)]
    monkeypatch.chdir(ROOT)
    exec(compile(block.replace('"alv-field.png"', repr(str(tmp_path / "alv-field.png"))), "README.md", "exec"), {})
    lines = capsys.readouterr().out.splitlines()
    assert [l.split()[0] for l in lines] == ["alv", "grad-nw", "rigid"]
    assert "failed 169" in lines[2] and "AAE     -" in lines[2]  # no depth in the panoramas
    assert float(lines[0].split("AAE")[1].split()[0]) < 30
