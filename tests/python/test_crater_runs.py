"""crater.run and crater.open_run: the CLI's run folder from Python, tables as numpy
structured arrays, stored states by time, frames on demand, and clear errors for a damaged
folder."""
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, SMALL_IMPACT, run_cli


@pytest.fixture(scope="module")
def impact_run(crater_module, tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "impact"
    scene = crater_module.Scene.from_yaml(SMALL_IMPACT)
    return crater_module.run(scene, out=str(out), quiet=True)


def test_run_writes_the_cli_folder_with_the_cli_hash(crater_module, crater_binary, impact_run, tmp_path):
    scene = tmp_path / "impact.yaml"
    scene.write_text(SMALL_IMPACT)
    code, _, err = run_cli(crater_binary, "run", str(scene), "--out", str(tmp_path / "cli"), "--quiet")
    assert code == 0, err
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert impact_run.status == "done"
    assert impact_run.summary["state_hash"] == cli["state_hash"]
    assert (tmp_path / "cli" / "energy.csv").read_text() == open(os.path.join(impact_run.path, "energy.csv")).read()


def test_tables_and_states(crater_module, impact_run):
    e, t = impact_run.energy, impact_run.trajectory
    assert e.dtype.names[:3] == ("t", "kinetic", "rotational")
    assert t.dtype.names == ("t", "x", "y", "vx", "vy", "omega", "fx", "fy", "torque")
    assert len(e) == len(t) == impact_run.summary["states_written"]
    np.testing.assert_allclose(impact_run.state_times, e["t"])
    state = impact_run.state(1.0e-3)
    assert state["time"] == pytest.approx(1.0e-3, abs=impact_run.state_times[1] / 2)
    n = impact_run.summary["n_particles"]
    assert state["x"].shape == (n,) and list(state["id"]) == list(range(n))
    # The projectile's row of the stored state is the trajectory's at that time.
    row = int(np.argmin(np.abs(t["t"] - state["time"])))
    p = int(np.flatnonzero(state["kind"] == 1)[0])
    assert state["x"][p] == pytest.approx(t["x"][row], rel=1e-9)
    assert state["y"][p] == pytest.approx(t["y"][row], rel=1e-9)
    assert len(state["contacts"]) > 0


def test_dataframe_where_pandas_is_installed(impact_run):
    pandas = pytest.importorskip("pandas")
    df = impact_run.dataframe("energy")
    assert isinstance(df, pandas.DataFrame) and list(df.columns)[0] == "t"


def test_frame_on_demand(crater_module, impact_run):
    if not crater_module.has_renderer:
        pytest.skip("built without the renderer")
    image = impact_run.frame(2.0e-3, colour="force", width=160, height=120)
    assert image.shape == (120, 160, 4) and image.dtype == np.uint8
    assert isinstance(image, crater_module.Frame) and image._repr_png_()[:4] == b"\x89PNG"
    # Not one colour: disks drawn on the background.
    assert len(np.unique(image.reshape(-1, 4), axis=0)) > 10
    speed = impact_run.frame(2.0e-3, colour="speed", width=160, height=120)
    assert not np.array_equal(image, speed)
    png = impact_run._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"


def damaged_copy(run, tmp_path):
    copy = tmp_path / "copy"
    shutil.copytree(run.path, copy)
    return copy


def test_damaged_run_folders_raise_clear_errors(crater_module, impact_run, tmp_path):
    with pytest.raises(crater_module.RunFolderError, match="no such directory"):
        crater_module.open_run(str(tmp_path / "absent"))
    copy = damaged_copy(impact_run, tmp_path)
    state = sorted((copy / "states").iterdir())[3]
    state.write_bytes(state.read_bytes()[:100])  # truncated
    run = crater_module.open_run(str(copy))
    with pytest.raises(crater_module.RunFolderError, match=state.name):
        run.state(run.state_times[3])
    (copy / "energy.csv").write_text("t,kinetic\n0,1\n0.1\n")
    with pytest.raises(crater_module.RunFolderError, match="energy.csv"):
        crater_module.open_run(str(copy)).energy
    (copy / "summary.json").write_text('{"status": "done", ')
    with pytest.raises(crater_module.RunFolderError, match="summary.json"):
        crater_module.open_run(str(copy))
    (copy / "summary.json").unlink()
    with pytest.raises(ValueError, match="summary.json: missing"):
        crater_module.open_run(str(copy))


def test_ctrl_c_keeps_the_cli_checkpoint_behaviour(crater_module, tmp_path):
    # A run long enough to be interrupted, in a child Python that gets SIGINT.
    out = tmp_path / "long"
    script = (
        "import crater, sys\n"
        f"scene = crater.Scene.from_yaml({SMALL_IMPACT!r}).set('time.end', 5.0)\n"
        "print('started', flush=True)\n"
        "try:\n"
        f"    crater.run(scene, out={str(out)!r}, quiet=True)\n"
        "except KeyboardInterrupt as e:\n"
        "    print('interrupted:', e, flush=True)\n"
        "    sys.exit(130)\n"
    )
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(crater_module.__file__)))
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=env)
    assert child.stdout.readline().strip() == "started"
    # Wait until the run is stepping (its first checkpoint is on disk), then Ctrl-C.
    import time
    for _ in range(600):
        if (out / "checkpoint.bin").exists():
            break
        time.sleep(0.05)
    time.sleep(0.3)
    child.send_signal(2)
    rest, _ = child.communicate(timeout=120)
    assert child.returncode == 130, rest
    assert "resume=True" in rest
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == "interrupted"
    assert (out / "checkpoint.bin").exists()
    assert crater_module.open_run(str(out)).status == "interrupted"


def test_examples_run_at_a_tiny_size(crater_module, tmp_path):
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(crater_module.__file__)),
               MPLBACKEND="Agg")
    for script, made in [("penetration_sweep.py", "penetration.png"), ("driven_intruder.py", "intruder.csv")]:
        out = tmp_path / script
        done = subprocess.run([sys.executable, os.path.join(ROOT, "examples", script), "--tiny",
                               "--out", str(out)], capture_output=True, text=True, env=env, check=False)
        assert done.returncode == 0, done.stdout + done.stderr
        assert (out / made).stat().st_size > 0
    depths = np.loadtxt(tmp_path / "penetration_sweep.py" / "penetration.csv", delimiter=",", skiprows=1)
    assert (depths[:, 1] > 0).all() and depths[1, 1] > depths[0, 1]  # faster goes deeper
    intruder = np.loadtxt(tmp_path / "driven_intruder.py" / "intruder.csv", delimiter=",", skiprows=1)
    assert np.all(np.diff(intruder[:, 1]) > 0)  # driven down throughout
    assert intruder[:, 3].mean() > 0 and intruder[:, 5].mean() > 0  # the bed pushes it up
