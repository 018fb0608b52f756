"""scripts/bed_displacement.py on hand-made beds: a known outward shift per band is found,
grains outside the depth window and non-grains are left out, the ids are matched even when
the end table lists them in another order, and the reach is the first band below a grain
diameter."""
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import bed_displacement as bd  # noqa: E402

ROW = [("id", int), ("kind", "U10"), ("x", float), ("y", float), ("radius", float)]


def table(rows):
    return np.array(rows, dtype=ROW)


def shifted_bed(shift_at_distance, d=0.01, surface=0.1, x_impact=0.5):
    """Grains on a grid 1 to 11 D below the surface, 0.5 to 19.5 D either side of the
    impact point; each moves outward by shift_at_distance(distance in D) and up by half
    that. Also a projectile, which moves far and must not count."""
    start, end = [], []
    k = 0
    for below in np.arange(1.0, 11.0, 0.5):
        for dist in np.arange(0.5, 20.0, 1.0):
            for side in (-1.0, 1.0):
                x0, y0 = x_impact + side * dist * d, surface - below * d
                s = shift_at_distance(dist)
                start.append((k, "grain", x0, y0, 0.001))
                end.append((k, "grain", x0 + side * s, y0 + 0.5 * s, 0.001))
                k += 1
    start.append((k, "projectile", x_impact, surface, d / 2))
    end.append((k, "projectile", x_impact + 1.0, surface - 1.0, d / 2))
    return table(start), table(end[::-1])  # the end table in another order


def test_a_known_shift_is_found_band_by_band():
    start, end = shifted_bed(lambda dist: 1e-3 * max(0.0, 10.0 - dist))
    p = bd.displacement_profile(start, end, 0.5, 0.1, 0.01, (2.0, 8.0), 2.0)
    # Band [2, 4) D holds the distances 2.5 and 3.5 D: shifts 7.5 and 6.5 mm, median 7 mm.
    out, up, n = p[2.0]
    assert out == pytest.approx(7e-3)
    assert up == pytest.approx(3.5e-3)
    # 12 depths (2 to 7.5 D below) x 2 distances x 2 sides; the projectile is not a grain.
    assert n == 12 * 2 * 2
    assert p[10.0][0] == pytest.approx(0.0)
    assert sorted(p) == [0.0, 2.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0]


def test_grains_outside_the_depth_window_do_not_count():
    # The shallow grains (above 2 D) move 5 cm, the others 1 mm: only the 1 mm is seen.
    start, end = shifted_bed(lambda dist: 1e-3)
    shallow = (0.1 - start["y"]) < 0.02
    moved = end.copy()
    order = {int(i): k for k, i in enumerate(end["id"])}
    for i in start["id"][shallow & (start["kind"] == "grain")]:
        moved["x"][order[int(i)]] += 0.05
    p = bd.displacement_profile(start, moved, 0.5, 0.1, 0.01, (2.0, 8.0), 2.0)
    assert all(v[0] == pytest.approx(1e-3) for v in p.values())


def test_reach_is_the_first_band_below_a_grain_diameter():
    start, end = shifted_bed(lambda dist: 1e-3 * max(0.0, 10.0 - dist))
    p = bd.displacement_profile(start, end, 0.5, 0.1, 0.01, (2.0, 8.0), 2.0)
    # Band [8, 10) D: shifts 1.5 and 0.5 mm, median 1 mm; band [10, 12) D: 0.
    assert bd.reach(p, 0.9e-3) == 10.0
    assert bd.reach(p, 1.2e-3) == 8.0
    assert bd.reach({0.0: (5e-3, 0.0, 1)}, 1e-3) is None


def test_mean_profile_averages_the_runs_that_have_a_band():
    m = bd.mean_profile([{0.0: (1.0, 2.0, 5), 2.0: (3.0, 0.0, 5)}, {0.0: (3.0, 4.0, 5)}])
    assert m[0.0] == (2.0, 3.0, 2)
    assert m[2.0] == (3.0, 0.0, 1)
