"""scripts/penetration_outcome.py on hand-built data: the velocity lookup after first contact,
the thresholds (buried above or below them) that separate buried from not-buried runs with
their misclassified counts, and the reading of a sweep folder (speed cut, buried = final
depth > D/2, velocities in units of the impact speed)."""
import csv
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import penetration_outcome as po  # noqa: E402


def test_velocity_after_takes_the_first_row_at_or_after_the_time():
    t = np.array([[0.0, 0, 0, 1.0, -40.0], [1e-4, 0, 0, 2.0, -8.0], [2e-4, 0, 0, 3.0, -6.0]])
    assert po.velocity_after(t, 1e-4) == (1e-4, 2.0, -8.0)
    assert po.velocity_after(t, 1.5e-4) == (2e-4, 3.0, -6.0)
    assert po.velocity_after(t, 3e-4) is None


def test_a_clean_split_has_no_errors_and_lies_between_the_two_groups():
    c, errors = po.best_threshold([0.02, 0.05, 0.07, 0.16, 0.20], [False, False, False, True, True])
    assert errors == 0
    assert c == (0.07 + 0.16) / 2


def test_an_overlap_counts_the_runs_on_the_wrong_side():
    # 0.25 is not buried but lies among the buried runs: one error at the best threshold.
    c, errors = po.best_threshold([0.02, 0.05, 0.16, 0.20, 0.25, 0.30], [False, False, True, True, False, True])
    assert errors == 1
    assert 0.05 < c < 0.16


def test_a_threshold_with_buried_below_it_counts_the_other_way():
    # Sideways speeds: the buried runs are the slow ones. 0.12 is buried among the fast runs.
    values = [0.01, 0.03, 0.05, 0.12, 0.15, 0.20, 0.30]
    buried = [True, True, True, True, False, False, False]
    c, errors = po.best_threshold(values, buried, buried_above=False)
    assert errors == 0 and 0.12 < c < 0.15
    c, errors = po.best_threshold(values, [True, True, False, True, False, False, False],
                                  buried_above=False)
    assert errors == 1 and 0.03 < c < 0.15
    # Read as buried above the threshold, the best split calls every run buried: 3 errors.
    assert po.best_threshold(values, buried)[1] == 3


def test_all_one_outcome_puts_the_threshold_outside_the_values():
    c, errors = po.best_threshold([0.1, 0.2, 0.3], [True, True, True])
    assert errors == 0 and c < 0.1


def write_run(root, name, diameter, speed, final_depth, impact_time, vx, vy):
    folder = root / "runs" / name
    folder.mkdir(parents=True)
    (folder / "summary.json").write_text(json.dumps({"projectile": {"impact_time": impact_time}}))
    rows = [[0.0, 0, 0, 0.0, -speed], [impact_time + 1e-4, 0, 0, vx, vy]]
    np.savetxt(folder / "trajectory.csv", rows, delimiter=",", header="t,x,y,vx,vy", comments="")
    return {"run": name, "diameter": diameter, "speed": speed, "seed": 1, "status": "done",
            "final_depth": final_depth}


def test_read_runs_keeps_fast_runs_and_scales_by_the_impact_speed(tmp_path):
    rows = [write_run(tmp_path, "a", 0.009, 40, 0.030, 2e-5, 2.0, -8.0),    # buried: 30 > 4.5 mm
            write_run(tmp_path, "b", 0.009, 40, 0.004, 2e-5, -6.0, -1.0),   # not: 4 < 4.5 mm
            write_run(tmp_path, "c", 0.009, 10, 0.020, 2e-5, 0.0, -3.0)]    # below the speed cut
    with open(tmp_path / "sweep.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    runs = po.read_runs(str(tmp_path), 1e-4, 20.0)
    assert len(runs) == 2
    a = next(r for r in runs if r["buried"])
    b = next(r for r in runs if not r["buried"])
    assert a["down"] == 8.0 / 40 and a["vx"] == 2.0 / 40 and a["after"] == 1e-4
    assert b["down"] == 1.0 / 40 and b["vx"] == 6.0 / 40
