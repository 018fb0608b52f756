"""scripts/sweep_stats.py on synthetic data with known parameters: noise-free data give
them back to tight tolerance; with seeded noise the 95 % intervals hold the true values
(in one case, and in about 95 % of 200); the AICc comparison picks the generating law on
clearly distinguishable data and says "not significant" where two laws coincide; paired
relative differences against hand-computed intervals."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "scripts"))
import sweep_stats as st  # noqa: E402

# The penetration sweep's speeds, five seeds each [m/s].
V = np.repeat(np.arange(5.0, 66.0, 5.0), 5)

LINE = (1.0e-3, 2.0e-4)        # d = a + b v: a [m], b [s]
POWER = (3.0e-3, 0.6)          # d = A v^n: A, n
PONCELET = (5.0e-3, 2.0e-3)    # d = A ln(1 + B v^2): A [m], B [s^2/m^2]


def line(v, a=LINE[0], b=LINE[1]):
    return a + b * v


def power(v, a=POWER[0], n=POWER[1]):
    return a * v ** n


def poncelet(v, a=PONCELET[0], b=PONCELET[1]):
    return a * np.log1p(b * v ** 2)


def noisy(y, sigma, seed):
    return y + np.random.default_rng(seed).normal(0.0, sigma, len(y))


# ---------------------------------------------------------------- noise-free recovery
def test_line_without_noise_recovers_slope_and_intercept():
    f = st.line_fit(V, line(V))
    assert f["slope"] == pytest.approx(LINE[1], rel=1e-10)
    assert f["intercept"] == pytest.approx(LINE[0], rel=1e-9)
    assert f["r2"] == pytest.approx(1.0, abs=1e-12)
    assert f["slope_ci"] < 1e-12


def test_power_without_noise_recovers_exponent_and_prefactor():
    f = st.power_fit(V, power(V))
    assert f["exponent"] == pytest.approx(POWER[1], abs=1e-6)
    assert f["prefactor"] == pytest.approx(POWER[0], rel=1e-5)
    assert f["rms"] < 1e-9


def test_poncelet_without_noise_recovers_a_and_b():
    f = st.poncelet_fit(V, poncelet(V))
    assert f["A"] == pytest.approx(PONCELET[0], rel=1e-5)
    assert f["B"] == pytest.approx(PONCELET[1], rel=1e-5)
    assert f["rms"] < 1e-9


# ---------------------------------------------------------------- intervals with noise
SIGMA = 0.3e-3  # m: about the seed-to-seed spread of the study's depths


def test_the_true_values_lie_in_the_95_percent_intervals_of_one_seeded_sample():
    lin = st.line_fit(V, noisy(line(V), SIGMA, 1))
    assert abs(lin["slope"] - LINE[1]) <= lin["slope_ci"]
    assert abs(lin["intercept"] - LINE[0]) <= lin["intercept_ci"]
    pw = st.power_fit(V, noisy(power(V), SIGMA, 2))
    assert abs(pw["exponent"] - POWER[1]) <= pw["exponent_ci"]
    assert abs(pw["prefactor"] - POWER[0]) <= pw["prefactor_ci"]
    pon = st.poncelet_fit(V, noisy(poncelet(V), SIGMA, 3))
    assert abs(pon["A"] - PONCELET[0]) <= pon["A_ci"]
    assert abs(pon["B"] - PONCELET[1]) <= pon["B_ci"]


@pytest.mark.parametrize("fit,model,keys", [
    (st.line_fit, line, [("slope", LINE[1])]),
    (st.power_fit, power, [("exponent", POWER[1])]),
    (st.poncelet_fit, poncelet, [("A", PONCELET[0]), ("B", PONCELET[1])]),
])
def test_intervals_cover_the_truth_about_95_percent_of_the_time(fit, model, keys):
    # 200 samples: a correct 95 % interval covers 190 on average, 183-197 at +-2.2 sd.
    trials = 200
    covered = {k: 0 for k, _ in keys}
    for seed in range(trials):
        f = fit(V, noisy(model(V), SIGMA, 1000 + seed))
        for k, truth in keys:
            covered[k] += abs(f[k] - truth) <= f[k + "_ci"]
    for k, _ in keys:
        assert 0.90 <= covered[k] / trials <= 0.99, (k, covered[k])


def test_intervals_widen_with_the_noise():
    small = st.power_fit(V, noisy(power(V), SIGMA, 5))
    large = st.power_fit(V, noisy(power(V), 4 * SIGMA, 5))
    assert large["exponent_ci"] == pytest.approx(4 * small["exponent_ci"], rel=0.25)


# ---------------------------------------------------------------- model comparison
def fits_of(v, d):
    return {"linear": st.line_fit(v, d), "power": st.power_fit(v, d), "poncelet": st.poncelet_fit(v, d)}


@pytest.mark.parametrize("name,model", [("linear", line), ("power", power), ("poncelet", poncelet)])
def test_the_comparison_picks_the_generating_law_when_they_differ_clearly(name, model):
    # Small noise (0.05 mm) against curvatures that differ by several tenths of a mm.
    c = st.compare_models(fits_of(V, noisy(model(V), 0.05e-3, 7)))
    assert c["best"] == name
    assert c["significant"]
    assert "significant" in c["verdict"] and "not significant" not in c["verdict"]
    assert c["weights"][name] > 0.9
    assert sum(c["weights"].values()) == pytest.approx(1.0)


def test_the_comparison_says_not_significant_when_two_laws_coincide():
    # d = b v is both a line (a = 0) and a power law (n = 1): with noise the two fits have
    # nearly the same residuals, so the difference in AICc is of order 1.
    d = noisy(2.0e-4 * V, SIGMA, 11)
    c = st.compare_models({"linear": st.line_fit(V, d), "power": st.power_fit(V, d)})
    assert not c["significant"]
    assert "not significant" in c["verdict"]
    assert abs(c["delta_aicc"][c["runner_up"]]) <= st.DELTA_AICC_SIGNIFICANT
    # And over many samples the two are told apart rarely.
    told_apart = sum(st.compare_models({"linear": st.line_fit(V, d), "power": st.power_fit(V, d)})["significant"]
                     for d in (noisy(2.0e-4 * V, SIGMA, 100 + s) for s in range(100)))
    assert told_apart <= 25


def test_aicc_by_hand():
    # RSS 2, n 10, p 2 (k = 3): 10 ln(0.2) + 6 + 2*3*4/(10-3-1).
    assert st.aicc(2.0, 10, 2) == pytest.approx(10 * math.log(0.2) + 6 + 4, rel=1e-12)
    assert math.isnan(st.aicc(1.0, 4, 2))


def test_t_quantiles_match_the_tables():
    assert st.t975(1) == pytest.approx(12.706, abs=1e-3)
    assert st.t975(10) == pytest.approx(2.228, abs=1e-3)
    for dof, t in [(40, 2.0211), (60, 2.0003), (120, 1.9799)]:
        assert st.t975(dof) == pytest.approx(t, abs=2e-4)


# ---------------------------------------------------------------- paired differences
def test_paired_relative_difference_by_hand():
    # r = 1 %, 3 %, 2 %: mean 2 %, s = 1 %, half-width 4.303 * 1 % / sqrt(3) = 2.484 %.
    p = st.paired_relative_difference([1.0, 2.0, 4.0], [1.01, 2.06, 4.08])
    assert p["n"] == 3
    assert p["mean"] == pytest.approx(0.02, abs=1e-12)
    assert p["ci"] == pytest.approx(4.303 * 0.01 / math.sqrt(3), rel=1e-9)
    assert p["passes"]  # [-0.5 %, 4.5 %] lies within +-5 %
    # Twice the differences: [-1.0 %, 9.0 %] does not.
    q = st.paired_relative_difference([1.0, 2.0, 4.0], [1.02, 2.12, 4.16])
    assert q["mean"] == pytest.approx(0.04, abs=1e-12)
    assert not q["passes"]


def test_pairs_needed_by_hand():
    # mean 2 %, s = 1 %: 3 pairs give 2 + 4.303 / sqrt(3) = 4.48 % <= 5 %, 2 give 10.98 %.
    assert st.pairs_needed(0.02, 0.01) == 3
    # mean 4 %, s = 2 %: t_{n-1} / sqrt(n) <= 0.5 first at n = 18 (2.110 / 4.243 = 0.497;
    # n = 17: 2.120 / 4.123 = 0.514).
    assert st.pairs_needed(0.04, 0.02) == 18
    assert st.pairs_needed(-0.04, 0.02) == 18  # the sign of the shift does not matter
    assert st.pairs_needed(0.05, 0.001) is None  # a shift of 5 %: no count of pairs passes
    assert st.pairs_needed(0.0, 1.0, most=100) is None  # more than `most`
    # The paired difference reports it from its own mean and spread, and a passing row
    # needs no more pairs than it has.
    p = st.paired_relative_difference([1.0, 2.0, 4.0], [1.01, 2.06, 4.08])
    assert p["pairs_needed"] == 3
    q = st.paired_relative_difference([1.0, 2.0, 4.0], [1.02, 2.12, 4.16])
    assert q["pairs_needed"] == 18


def test_pairing_removes_the_bed_to_bed_spread():
    # Beds differ by +-20 % from one another; the finer set-up adds 1 % +- 0.2 % to each.
    rng = np.random.default_rng(3)
    base = 10.0e-3 * (1 + 0.2 * rng.standard_normal(5))
    other = base * (1.01 + 0.002 * rng.standard_normal(5))
    p = st.paired_relative_difference(base, other)
    assert p["low"] <= 0.01 <= p["high"]
    assert p["passes"]
    # Unpaired (shuffled), the same numbers say nothing within +-5 %.
    q = st.paired_relative_difference(base, other[::-1])
    assert not q["passes"]


def test_pairs_with_a_missing_run_are_left_out():
    p = st.paired_relative_difference([1.0, float("nan"), 1.0, 1.0], [1.01, 1.0, 1.03, 1.02])
    assert p["n"] == 3
    assert p["mean"] == pytest.approx(0.02, abs=1e-12)


def test_paired_log_exponent_by_hand():
    # x from 1 to 4 (ln 4), ratios 2, 4, 8: n_i = 0.5, 1, 1.5; mean 1, s = 0.5,
    # half-width 4.303 * 0.5 / sqrt(3).
    p = st.paired_log_exponent(1.0, 4.0, [1.0, 2.0, 3.0], [2.0, 8.0, 24.0])
    assert p["n"] == 3
    assert p["mean"] == pytest.approx(1.0, abs=1e-12)
    assert p["ci"] == pytest.approx(4.303 * 0.5 / math.sqrt(3), rel=1e-9)


def test_paired_log_exponent_recovers_a_known_exponent_and_drops_non_positive_pairs():
    # y = c_i x^0.5 with beds c_i spread by +-30 % and 2 % noise per run; one pair has a
    # rebound (negative depth) and one a missing run: both are left out.
    rng = np.random.default_rng(5)
    c = 1.0e-2 * (1 + 0.3 * rng.standard_normal(6)) ** 2
    ref = c * 2500 ** 0.5 * (1 + 0.02 * rng.standard_normal(6))
    oth = c * 7800 ** 0.5 * (1 + 0.02 * rng.standard_normal(6))
    ref[4], oth[5] = -1.0e-3, float("nan")
    p = st.paired_log_exponent(2500, 7800, ref, oth)
    assert p["n"] == 4
    assert p["low"] <= 0.5 <= p["high"]
    assert p["ci"] < 0.1


# ---------------------------------------------------------------- through plot_sweep.py
def plot_sweep(tmp_path, lines, *args):
    """Writes `lines` as tmp_path/sweep.csv, runs scripts/plot_sweep.py on it with `args` into
    tmp_path/plots and returns its fits.json."""
    import json
    import subprocess
    (tmp_path / "sweep.csv").write_text("\n".join(lines) + "\n")
    script = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "plot_sweep.py")
    subprocess.run([sys.executable, script, "--table", str(tmp_path / "sweep.csv"), "--runs",
                    str(tmp_path / "runs"), "--out", str(tmp_path / "plots"), *args, "--quiet"], check=True)
    return json.loads((tmp_path / "plots" / "fits.json").read_text())


def test_plot_sweep_reports_the_comparison_of_a_penetration_table(tmp_path):
    pytest.importorskip("matplotlib")
    d = noisy(poncelet(V), 0.05e-3, 21)
    lines = ["run,speed,seed,status,max_depth,final_depth,impact_time"]
    for k, (v, dk) in enumerate(zip(V, d)):
        lines.append(f"r{k},{v:g},{k % 5 + 1},done,{dk!r},{0.9 * dk!r},")
    fits = plot_sweep(tmp_path, lines, "--kind", "penetration", "--x", "speed")["max_depth"]["None"]
    assert fits["comparison"]["best"] == "poncelet"
    assert fits["comparison"]["significant"]
    assert fits["poncelet"]["B"] == pytest.approx(PONCELET[1], rel=0.1)
    assert "significant" in (tmp_path / "plots" / "analysis.md").read_text()


def test_plot_sweep_convergence_pairs_each_set_up_with_the_reference_by_seed(tmp_path):
    pytest.importorskip("matplotlib")
    # Beds differ by up to 30 % from seed to seed; "wide" adds 1 % +- 0.3 % to each bed's
    # depth (passes), "deep" adds 10 % (fails), in the sweep file's order study, wide, deep.
    rng = np.random.default_rng(5)
    base = {s: 10.0e-3 * (1 + 0.3 * rng.uniform(-1, 1)) for s in (1, 2, 3)}
    factor = {"study": lambda: 1.0, "wide": lambda: 1.01 + 0.003 * rng.standard_normal(),
              "deep": lambda: 1.10 + 0.003 * rng.standard_normal()}
    lines = ["run,bed_size,speed,seed,status,max_depth,final_depth,final_x_offset"]
    for setup in ("study", "wide", "deep"):
        for speed in (35, 65):
            for seed in (1, 2, 3):
                d = base[seed] * speed / 35 * factor[setup]()
                lines.append(f"{setup}-{speed}-{seed},{setup},{speed},{seed},done,{d!r},{d!r},0.001")
    fits = plot_sweep(tmp_path, lines, "--kind", "convergence", "--x", "bed_size", "--group", "speed",
                      "--ensemble", "seed")
    assert fits["reference"] == "study"
    for speed in ("35", "65"):
        wide = fits["paired"][speed]["wide"]["max_depth"]
        deep = fits["paired"][speed]["deep"]["max_depth"]
        assert wide["n"] == 3 and wide["passes"] and wide["low"] <= 0.01 <= wide["high"]
        assert deep["n"] == 3 and not deep["passes"] and deep["low"] <= 0.10 <= deep["high"]
        assert wide["pairs_needed"] <= 3  # it passes with its own pairs
        assert deep["pairs_needed"] is None  # a 10 % shift: no count of pairs passes
    assert "FAIL" in (tmp_path / "plots" / "analysis.md").read_text()
    assert "| FAIL | none |" in (tmp_path / "plots" / "analysis.md").read_text()


def test_plot_sweep_convergence_pairs_the_spin_drift_of_each_seed(tmp_path):
    pytest.importorskip("matplotlib")
    # Offsets x(-1000) = +d_s / 2 and x(+1000) = -d_s / 2, so the drift of seed s is d_s;
    # the "stiff" set-up scales each seed's drift by 0.8: r = -20 % on every seed.
    drifts = {1: 15e-3, 2: 22e-3, 3: 21e-3}
    lines = ["run,kn,omega,seed,status,max_depth,final_depth,final_x_offset"]
    for kn, scale in (("soft", 1.0), ("stiff", 0.8)):
        for omega, sign in ((-1000, 0.5), (1000, -0.5)):
            for seed, d in drifts.items():
                lines.append(f"{kn}-{omega}-{seed},{kn},{omega},{seed},done,0.03,0.03,{sign * d * scale!r}")
    fits = plot_sweep(tmp_path, lines, "--kind", "convergence", "--x", "kn", "--group", "omega",
                      "--ensemble", "seed")
    drift = fits["paired"]["drift"]["1000"]["stiff"]
    assert drift["n"] == 3 and drift["mean"] == pytest.approx(-0.2)
    assert drift["reference_mm"] == pytest.approx([15.0, 22.0, 21.0])
    assert not drift["passes"]
    assert "drift x(−w) − x(+w)" in (tmp_path / "plots" / "analysis.md").read_text()
