"""The unpaired comparison of two sweeps: Welch's difference against a hand computation, its
interval holding a known shift in about 95 % of seeded cases, and scripts/compare_sweeps.py
on two small hand-made tables (the means, the buried counts, a missing column refused)."""
import csv
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import compare_sweeps  # noqa: E402
import sweep_stats as st  # noqa: E402


def test_welch_difference_by_hand():
    # Means 2 and 5; variances of the means 1/3 and (20/3)/4 = 5/3: se = sqrt(2);
    # nu = 4 / ((1/3)^2 / 2 + (5/3)^2 / 3) = 4.075..., rounded down to 4: t = 2.776.
    d = st.welch_difference([1.0, 2.0, 3.0], [2.0, 4.0, 6.0, 8.0])
    assert d["difference"] == pytest.approx(3.0)
    assert d["se"] == pytest.approx(math.sqrt(2.0))
    assert d["dof"] == pytest.approx(4.0 / ((1.0 / 3.0) ** 2 / 2 + (5.0 / 3.0) ** 2 / 3))
    assert d["ci"] == pytest.approx(2.776 * math.sqrt(2.0))
    assert d["relative"] == pytest.approx(1.5)
    assert d["relative_ci"] == pytest.approx(2.776 * math.sqrt(2.0) / 2.0)


def test_welch_difference_needs_two_of_each():
    assert math.isnan(st.welch_difference([1.0], [2.0, 3.0])["difference"])


def test_welch_interval_holds_a_known_shift_about_95_percent_of_the_time():
    rng = np.random.default_rng(7)
    held = 0
    for _ in range(400):
        a = rng.normal(10.0, 1.0, 5)
        b = rng.normal(12.0, 2.0, 5)  # unequal spreads: where Welch differs from Student
        d = st.welch_difference(a, b)
        held += d["low"] <= 2.0 <= d["high"]
    # Rounding nu down makes the interval a little conservative.
    assert 0.93 <= held / 400 <= 0.995


def write_table(path, rows):
    header = ["run", "diameter", "speed", "seed", "status", "max_depth", "final_depth"]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        for diameter, speed, seed, depth, final in rows:
            w.writerow([f"d{diameter}_v{speed}_s{seed}", diameter, speed, seed, "done", depth, final])


def test_compare_sweeps_tables(tmp_path, capsys):
    ref, other = tmp_path / "ref.csv", tmp_path / "other.csv"
    # 6 mm at 10 m/s: depths 10, 12, 14 mm against 15, 17, 19 mm (+5 mm, +42 %); one
    # reference run ends 2 mm down, less than D/2 = 3 mm: not buried.
    write_table(ref, [("6.0e-3", 10, s, d, f) for s, d, f in ((1, 0.010, 0.010), (2, 0.012, 0.002), (3, 0.014, 0.014))])
    write_table(other, [("6.0e-3", 10, s, d, d) for s, d in ((1, 0.015), (2, 0.017), (3, 0.019))])
    assert compare_sweeps.main([str(ref), str(other)]) == 0
    out = capsys.readouterr().out
    assert "| 10 | 12 ± 1.2 | 17 ± 1.2 | +5 ± " in out
    assert "+42 %" in out
    assert "| 2/3, 3/3 |" in out
    assert "buried: 2 of 3 (reference), 3 of 3 (other)" in out


def test_compare_sweeps_refuses_a_missing_column(tmp_path):
    ref = tmp_path / "ref.csv"
    write_table(ref, [("6.0e-3", 10, 1, 0.01, 0.01), ("6.0e-3", 10, 2, 0.01, 0.01)])
    with pytest.raises(SystemExit):
        compare_sweeps.main([str(ref), str(ref), "--quantity", "depth_at_0.005"])
