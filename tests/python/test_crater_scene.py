"""crater.Scene against `crater check`: the same checks and messages for bad keys and values
(ValueError), and check() giving the figures the command prints."""
import re

import pytest

from conftest import run_cli


def cli_error(binary, scene, *sets):
    code, _, err = run_cli(binary, "check", scene, *[f"--set={s}" for s in sets])
    assert code == 2, err
    prefix = "crater: error: "
    assert err.startswith(prefix)
    return err[len(prefix):].strip()


@pytest.mark.parametrize("key,value,text", [
    ("projectile.velcity", [0, -30], "[0, -30]"),   # unknown key: did-you-mean
    ("contact.restitution", 2, "2"),                # out of range
    ("bed.count", "many", "many"),                  # not a number
    ("time.end", -1.0, "-1.0"),
])
def test_bad_values_raise_the_cli_message(crater_module, crater_binary, scene_path, key, value, text):
    scene = crater_module.Scene.load(scene_path("default.yaml"))
    expected = cli_error(crater_binary, scene_path("default.yaml"), f"{key}={text}")
    with pytest.raises(ValueError) as raised:
        scene.set(key, value)
    assert str(raised.value) == expected
    assert isinstance(raised.value, crater_module.InputError)
    assert scene.sets == []  # a refused value leaves the scene as it was


def test_set_changes_the_scene(crater_module, scene_path):
    scene = crater_module.Scene.load(scene_path("default.yaml"))
    before = scene.yaml
    scene.set("projectile.velocity", [0, -30]).set("bed.seed", 3)
    assert scene.sets == ["projectile.velocity=[0, -30]", "bed.seed=3"]
    assert "-30" in scene.yaml and "-30" not in before
    assert scene.yaml != before


def test_missing_file_is_an_input_error(crater_module, tmp_path):
    with pytest.raises(ValueError, match="nothere.yaml"):
        crater_module.Scene.load(str(tmp_path / "nothere.yaml"))


def printed(text, pattern):
    match = re.search(pattern, text)
    assert match, f"{pattern!r} not in {text}"
    return float(match.group(1))


def test_check_gives_what_crater_check_prints(crater_module, crater_binary, scene_path):
    for name, sets in [("two_disks.yaml", []), ("default.yaml", ["contact.restitution=0.7"])]:
        code, out, err = run_cli(crater_binary, "check", scene_path(name), *[f"--set={s}" for s in sets])
        assert code == 0, err
        scene = crater_module.Scene.load(scene_path(name))
        for s in sets:
            key, value = s.split("=")
            scene.set(key, float(value))
        c = scene.check()
        assert c["bodies"] == int(printed(out, r"bodies: (\d+)"))
        def same(value, pattern, digits):
            shown = printed(out, pattern)
            assert f"{value:.{digits}g}" == f"{shown:.{digits}g}", (pattern, value, shown)

        same(c["dt"], r"time step dt = (\S+) s", 5)
        same(c["dt_limit"], r"stability limit (\S+) s", 5)
        same(c["contact_time"], r"t_c = (\S+) s", 5)
        same(c["damping_ratio"], r"damping ratio (\S+) ", 5)
        same(c["steps"], r": (\S+) steps", 4)
        assert c["limiting_pair"] in out
        lines = [l for l in out.splitlines() if " r = " in l and "m = " in l]
        assert len(lines) == len(c["groups"])
        for line, group in zip(lines, c["groups"]):
            assert group["label"] in line
            assert f"m = {group['mass']:.4g} kg" in line


def test_check_gives_each_group_material_and_the_pair_table(crater_module):
    # A steel disk on two glass disks: the glass-steel entry gives e = 0.6 and the mixing
    # rule the friction min(0.5, 0.2); steel-steel and glass-glass are the materials' own.
    scene = crater_module.Scene.from_yaml(
        "name: mixed\ndomain: {width: 0.05, height: 0.05}\n"
        "materials: [{name: glass, density: 2500, friction: 0.5},"
        " {name: steel, density: 7800, restitution: 0.9, friction: 0.2}]\n"
        "contacts: [{pair: [steel, glass], restitution: 0.6}]\n"
        "bodies:\n"
        "  - {x: 0.010, y: 0.01, radius: 1.0e-3, material: glass}\n"
        "  - {x: 0.020, y: 0.01, radius: 1.0e-3, material: glass}\n"
        "  - {x: 0.015, y: 0.02, radius: 2.0e-3, material: steel}\n")
    c = scene.check()
    assert sorted(g["material"] for g in c["groups"]) == ["glass", "steel"]
    pairs = {tuple(sorted(p["pair"])): p for p in c["material_pairs"]}
    assert set(pairs) == {("glass", "glass"), ("glass", "steel"), ("steel", "steel")}
    mixed = pairs[("glass", "steel")]
    assert mixed["restitution"] == pytest.approx(0.6) and mixed["restitution_from_entry"]
    assert mixed["friction"] == pytest.approx(0.2) and not mixed["friction_from_entry"]
    assert pairs[("steel", "steel")]["restitution"] == pytest.approx(0.9)
    assert pairs[("glass", "glass")]["friction"] == pytest.approx(0.5)
