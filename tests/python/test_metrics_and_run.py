"""occam.metrics against the command line's metrics.json, and occam.run / occam.load, stopped
and resumed."""

import json
import os
import signal
import subprocess
import sys

import pytest

import occam


def _timing_keys(results_dir):
    with open(results_dir / "columns.json") as f:
        columns = json.load(f)["columns"]
    return {name.split(".", 1)[1] for name, c in columns.items()
            if c["kind"] == "timing" and name.startswith("metrics.")}


def test_metrics_from_python_equal_the_command_lines(tmp_path, source_dir, occam_binary):
    subprocess.run([occam_binary, "run", str(source_dir / "experiments/quickstart.toml"),
                    "--results", str(tmp_path), "--set", "intersect.method=hierarchical"],
                   check=True)
    folder = tmp_path / "quickstart"
    timing = _timing_keys(folder)
    compared_points = 0
    for point in folder.iterdir():
        if not (point / "metrics.json").is_file():
            continue
        keys = json.loads((point / "params.json").read_text())
        if keys["scene.object"] != "procedural:two_spheres":
            continue
        cli = json.loads((point / "metrics.json").read_text())["metrics"]
        scene = occam.Scene(**keys)
        rays = scene.rays()
        impostor = occam.capture(scene, camera=keys["impostor.camera"])
        answers = impostor.intersect(rays, method=keys["intersect.method"],
                                     device=keys["intersect.device"])
        ours = occam.metrics(scene, rays, answers)
        compared = [k for k in ours if k not in timing]
        assert len(compared) > 30
        assert {"coverage", "hidden_coverage", "truth_hits"} <= set(compared)
        assert {k: ours[k] for k in compared} == {k: cli[k] for k in compared}
        compared_points += 1
    assert compared_points == 2  # the pinhole's and the SPOC's


def _descriptor(tmp_path):
    path = tmp_path / "small.toml"
    path.write_text("""
[experiment]
name = "small"
[scene]
object = "procedural:two_spheres"
eye_resolution = 48
[impostor]
resolution = 64
[sweep]
"intersect.method" = ["billboard", "curve", "hierarchical"]
""")
    return path


def test_run_and_load_give_the_table_with_units(tmp_path):
    seen = []
    summary = occam.run(_descriptor(tmp_path), results=tmp_path / "results",
                        progress=lambda done, total: seen.append((done, total)))
    assert summary["points"] == 3 and summary["computed"] == 3 and summary["failed"] == 0
    assert seen == [(1, 3), (2, 3), (3, 3)]
    table = occam.load(summary["dir"])
    methods = sorted(table["param.intersect.method"])
    assert methods == ["billboard", "curve", "hierarchical"]
    units = table.attrs["units"] if hasattr(table, "attrs") else table.units
    assert units["metrics.coverage"] == "fraction" and units["metrics.ns_per_ray"] == "ns"
    with pytest.raises(occam.Error):
        occam.load(tmp_path / "nowhere")


def test_ctrl_c_stops_between_points_and_a_rerun_resumes(tmp_path):
    results = tmp_path / "results"
    with pytest.raises(KeyboardInterrupt):
        occam.run(_descriptor(tmp_path), results=results,
                  progress=lambda done, total: os.kill(os.getpid(), signal.SIGINT))
    folder = results / "small"
    done = [p for p in folder.iterdir() if (p / "metrics.json").is_file()]
    assert 1 <= len(done) < 3
    table = occam.load(folder)
    assert len(table["point"]) == 3 and (table["status"] == "ok").sum() == len(done)
    summary = occam.run(_descriptor(tmp_path), results=results)
    assert summary["skipped"] == len(done) and summary["computed"] == 3 - len(done)


def test_without_pandas_load_gives_a_dict_of_arrays_with_units(tmp_path, monkeypatch):
    summary = occam.run(_descriptor(tmp_path), results=tmp_path / "results", progress=lambda *_: None)
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    table = occam.load(summary["dir"])
    assert isinstance(table, dict) and not hasattr(table, "attrs")
    assert table["metrics.coverage"].dtype.kind == "f" and len(table["point"]) == 3
    assert table.units["metrics.coverage"] == "fraction"


def test_without_a_callback_run_shows_a_tqdm_bar(tmp_path, capfd):
    pytest.importorskip("tqdm")
    occam.run(_descriptor(tmp_path), results=tmp_path / "results")
    assert "3/3" in capfd.readouterr().err


def test_a_results_folder_without_its_schema_or_rows_is_an_occam_error(tmp_path):
    (tmp_path / "results.csv").write_text("")
    with pytest.raises(occam.Error, match="columns.json"):
        occam.load(tmp_path)
    (tmp_path / "columns.json").write_text("{}")
    with pytest.raises(occam.Error, match="empty"):
        occam.load(tmp_path)


def test_run_reports_progress_only_through_python(tmp_path, capfd):
    occam.run(_descriptor(tmp_path), results=tmp_path / "results", progress=lambda *_: None)
    assert "[1/3]" not in capfd.readouterr().out


def test_a_set_key_that_is_not_a_string_is_an_occam_error(tmp_path):
    with pytest.raises(occam.Error) as e:
        occam.run(_descriptor(tmp_path), results=tmp_path / "results", set={1: 2})
    assert e.value.expected == "a string"
