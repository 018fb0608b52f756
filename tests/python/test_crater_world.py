"""crater.World stepped from Python: the same bits as `crater run` (state hash), numpy views
that copy nothing and follow the world as it steps, full-step velocities, contacts, and a
velocity set between steps."""
import json
import os

import numpy as np
import pytest

from conftest import SMALL_IMPACT, run_cli


def cli_run(binary, scene, out, *sets):
    code, _, err = run_cli(binary, "run", scene, "--out", str(out), "--quiet", *[f"--set={s}" for s in sets])
    assert code == 0, err
    with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def step_like_the_cli(world, end):
    """The run loop's stepping: until the end time, to within half a step."""
    while world.time < end - 0.5 * world.dt:
        world.step()


def test_two_disks_stepped_from_python_give_the_cli_state_hash(crater_module, crater_binary,
                                                                scene_path, tmp_path):
    summary = cli_run(crater_binary, scene_path("two_disks.yaml"), tmp_path / "cli")
    scene = crater_module.Scene.load(scene_path("two_disks.yaml"))
    one_by_one = crater_module.World(scene)
    step_like_the_cli(one_by_one, scene.end_time)
    assert one_by_one.steps == summary["steps"]
    assert str(one_by_one.state_hash()) == summary["state_hash"]
    # In chunks (advance() and one closing half-kick a chunk): the same bits.
    chunked = crater_module.World(scene)
    left = summary["steps"]
    while left > 0:
        chunked.step(min(7, left))
        left -= 7
    assert str(chunked.state_hash()) == summary["state_hash"]
    # The velocities the views show are the full-step ones final_state.csv holds.
    final = np.genfromtxt(tmp_path / "cli" / "final_state.csv", delimiter=",", names=True,
                          dtype=None, encoding="utf-8")
    rows = [chunked.index_of(i) for i in final["id"]]
    np.testing.assert_allclose(chunked.vx[rows], final["vx"], rtol=1e-11, atol=1e-14)
    np.testing.assert_allclose(chunked.x[rows], final["x"], rtol=1e-11, atol=1e-14)
    # A rebound at half the speed (restitution 0.5): the disks move apart at about 1 m/s.
    assert chunked.vx[chunked.index_of(0)] < -0.4 and chunked.vx[chunked.index_of(1)] > 0.4


def test_a_bed_impact_stepped_from_python_gives_the_cli_state_hash(crater_module, crater_binary,
                                                                    tmp_path):
    path = tmp_path / "impact.yaml"
    path.write_text(SMALL_IMPACT)
    summary = cli_run(crater_binary, str(path), tmp_path / "cli")
    world = crater_module.World(crater_module.Scene.load(str(path)), threads=2)
    left = summary["steps"]
    while left > 0:
        world.step(min(100, left))
        left -= 100
    assert world.time == pytest.approx(summary["sim_time"], rel=1e-12)
    assert str(world.state_hash()) == summary["state_hash"]


def address(a):
    return a.__array_interface__["data"][0]


def test_views_copy_nothing_and_follow_the_world(crater_module, scene_path):
    world = crater_module.World(crater_module.Scene.load(scene_path("two_disks.yaml")))
    x, vx, force, ids = world.x, world.vx, world.contact_force, world.ids
    x0 = x.copy()
    assert address(world.x) == address(x) and address(world.vx) == address(vx)
    assert address(world.contact_force) == address(force)
    assert force.strides == (32,)  # a field of the engine's 32-byte contact sums, in place
    assert sorted(ids.tolist()) == [0, 1]
    for a in (x, vx, force, ids, world.radius, world.omega):
        assert not a.flags.writeable and not a.flags.owndata
    with pytest.raises(ValueError):
        x[0] = 1.0
    world.step(20)
    assert address(world.x) == address(x)
    assert not np.array_equal(x, x0)  # the same array, changed by the steps
    np.testing.assert_array_equal(x, np.asarray(world.x))
    # The disks touch after about 800 steps (0.1 mm apart, closing at 2 m/s): then the force
    # view shows the contact.
    assert force.max() == 0.0
    for _ in range(200):
        world.step(10)
        if force.max() > 0.0:
            break
    assert force.max() > 0.0 and world.steps < 2000
    # A view keeps the world alive.
    del world
    assert np.isfinite(x).all()


def test_contacts_and_energy(crater_module, scene_path):
    world = crater_module.World(crater_module.Scene.load(scene_path("two_disks.yaml")))
    assert len(world.contacts()) == 0
    while len(world.contacts()) == 0:
        world.step(1)
    c = world.contacts()
    assert c.dtype.names == ("i", "j", "normal_force", "tangential_force")
    assert sorted([int(c["i"][0]), int(c["j"][0])]) == [0, 1]
    for body in (0, 1):
        assert world.contact_force[world.index_of(body)] > 0.0
    assert c["normal_force"][0] > 0.0
    e = world.energy()
    assert e["kinetic"] > 0 and abs(e["residual"]) < 1e-3 * e["kinetic"]


def test_set_velocity_between_steps(crater_module, scene_path):
    world = crater_module.World(crater_module.Scene.load(scene_path("two_disks.yaml")))
    k = world.index_of(0)
    world.set_velocity(0, (0.0, 2.0))
    y0, x0 = world.y[k], world.x[k]
    world.step(10)  # free flight, no gravity: y grows by 10 dt 2 m/s exactly enough
    assert world.vy[k] == 2.0 and world.vx[k] == 0.0
    assert world.y[k] - y0 == pytest.approx(10 * world.dt * 2.0, rel=1e-12)
    assert world.x[k] == x0
    with pytest.raises(IndexError):
        world.set_velocity(99, (0.0, 0.0))
    with pytest.raises(ValueError, match="must be finite"):
        world.set_velocity(0, (float("nan"), 0.0))
    assert world.vy[k] == 2.0


def test_add_body_between_steps(crater_module, scene_path):
    world = crater_module.World(crater_module.Scene.load(scene_path("two_disks.yaml")))
    world.step(2400)  # the disks have collided (after about 800 steps) and move apart at 0.5 m/s
    k0 = world.index_of(0)
    assert world.vx[k0] < 0
    e_before = world.energy()
    x = world.x
    with pytest.raises(RuntimeError, match="views"):
        world.add_body(x=-3e-3, y=0.0, radius=0.75e-3, vx=5.0)
    del x
    with pytest.raises(ValueError, match="overlaps body 0"):
        world.add_body(x=float(world.x[k0]), y=0.0, radius=0.75e-3)
    with pytest.raises(ValueError, match="step of at most"):
        world.add_body(x=0.05, y=0.05, radius=1e-6)  # light: its contacts need a shorter step
    with pytest.raises(ValueError, match="must be finite"):
        world.add_body(x=-3e-3, y=0.0, radius=0.75e-3, vx=float("nan"))
    new = world.add_body(x=-3e-3, y=0.0, radius=0.75e-3, density=2500, vx=5.0)
    assert new == 2 and len(world) == 3 and sorted(world.ids.tolist()) == [0, 1, 2]
    e_after = world.energy()
    # Its kinetic energy enters the balance: the residual does not jump.
    assert e_after["kinetic"] > e_before["kinetic"]
    assert abs(e_after["residual"] - e_before["residual"]) < 1e-9 * e_after["kinetic"]
    # It meets disk 0, which the rebuilt neighbour lists must see.
    met = False
    for _ in range(1000):
        world.step(5)
        pairs = {tuple(sorted((int(c["i"]), int(c["j"])))) for c in world.contacts()}
        if (0, 2) in pairs:
            met = True
            break
    assert met
    world.step(2000)
    assert world.vx[world.index_of(2)] < 5.0  # it was slowed by the contact
    # The balance holds as in a collision of two (relative to the energy moved: 7e-4 there).
    e = world.energy()
    assert abs(e["residual"]) < 5e-3 * (e["kinetic"] + e["dissipated_normal"] + e["dissipated_friction"])


def test_add_body_into_a_bed_gives_the_same_bits_on_two_threads(crater_module):
    # The threaded step keeps layouts of the lists between builds: after add_body they must
    # follow the new lists, or two threads would part from one.
    hashes = []
    for threads in (1, 2):
        world = crater_module.World(crater_module.Scene.from_yaml(SMALL_IMPACT), threads=threads)
        world.step(2000)
        grains = world.kinds == 0
        left = np.abs(world.x - 0.005) < 1.5e-3  # away from the projectile, which falls at the middle
        top = float(np.max((world.y + world.radius)[grains & left]))
        del grains, left
        new = world.add_body(x=0.005, y=top + 1.2e-3, radius=1.0e-3, density=2500, vy=-3.0)
        landed = False
        for _ in range(30):
            world.step(100)
            landed = landed or new in {int(i) for c in world.contacts() for i in (c["i"], c["j"])}
        hashes.append(world.state_hash())
        assert len(world) == 152
        assert landed and world.vy[world.index_of(new)] > 0  # it struck the bed and bounced
    assert hashes[0] == hashes[1]


def test_ctrl_c_stops_a_long_step(crater_module, scene_path):
    # A child Python stepping far more than it could finish; SIGINT ends it with
    # KeyboardInterrupt and the world settled (full-step velocities, steps counted).
    import signal
    import subprocess
    import sys
    script = (
        "import crater, sys\n"
        f"w = crater.World(crater.Scene.load({scene_path('two_disks.yaml')!r}))\n"
        "print('stepping', flush=True)\n"
        "try:\n"
        "    w.step(10**12)\n"
        "except KeyboardInterrupt:\n"
        "    w2 = crater.World(crater.Scene.load(sys.argv[1]))\n"
        "    w2.step(w.steps)\n"
        "    print('stopped', w.steps > 0, w.state_hash() == w2.state_hash(), flush=True)\n"
    )
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(crater_module.__file__)))
    child = subprocess.Popen([sys.executable, "-c", script, scene_path("two_disks.yaml")],
                             stdout=subprocess.PIPE, text=True, env=env)
    assert child.stdout.readline().strip() == "stepping"
    import time
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    assert out.strip() == "stopped True True"
