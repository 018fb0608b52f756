"""Statistics of a crater sweep: least-squares fits with Student-t intervals, a model
comparison by AICc, paired differences and unpaired (Welch) ones (numpy only; used by plot_sweep.py, tested by
tests/python/test_sweep_stats.py).

Every fit is least squares in the fitted quantity itself (a depth in m, not its log), so the
three laws of depth against speed are compared on the same residuals:
    line      d = a + b v
    power     d = A v^n
    Poncelet  d = A ln(1 + B v^2)   (m v' = -(F0 + c v^2): A = m / 2c, B = c / F0)
Intervals are 95 %: estimate +- t_{0.975, n-p} * se, se from s^2 (J^T J)^-1 at the optimum
(J the Jacobian of the model in its parameters, s^2 = RSS / (n - p)); exact for the line,
to first order for the two nonlinear laws.
"""
import math

import numpy as np

# Models closer than this in AICc are not told apart (Burnham and Anderson 2002: a
# difference <= 2 means substantial support for both).
DELTA_AICC_SIGNIFICANT = 2.0


def t975(dof):
    """Two-sided 95 % quantile of Student's t (table to 30, then the Cornish-Fisher series)."""
    table = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
             2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
             2.060, 2.056, 2.052, 2.048, 2.045, 2.042]
    if dof < 1:
        return float("nan")
    if dof <= 30:
        return table[dof - 1]
    z = 1.959964
    return z + (z ** 3 + z) / (4 * dof) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * dof ** 2)


def aicc(rss, n, p):
    """AICc of a least-squares fit with p parameters and Gaussian errors of unknown variance
    (k = p + 1 estimated quantities): n ln(RSS/n) + 2k + 2k(k+1)/(n-k-1). NaN when n <= k + 1."""
    k = p + 1
    if n <= k + 1:
        return float("nan")
    rss = max(rss, 1e-300 * n)  # a noise-free fit: a finite, very low AICc
    return n * math.log(rss / n) + 2 * k + 2 * k * (k + 1) / (n - k - 1)


def _intervals(jacobian, resid, n, p):
    """The 95 % half-widths of the parameters from the Jacobian at the optimum."""
    rss = float(resid @ resid)
    s2 = rss / (n - p)
    try:
        cov = np.linalg.inv(jacobian.T @ jacobian) * s2
    except np.linalg.LinAlgError:
        return [float("nan")] * p, rss
    return [float(t975(n - p) * math.sqrt(max(c, 0.0))) for c in np.diag(cov)], rss


def _summary(resid, n, p, rss):
    return {"rms": math.sqrt(rss / n), "n": n, "aicc": aicc(rss, n, p)}


def line_fit(x, y):
    """Least squares y = a + b x; slope, intercept, their 95 % half-widths, R^2, rms, AICc."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    n = len(x)
    if n < 3 or np.ptp(x) == 0:
        return None
    jac = np.column_stack([x, np.ones(n)])
    coef = np.linalg.lstsq(jac, y, rcond=None)[0]
    resid = y - jac @ coef
    (slope_ci, intercept_ci), rss = _intervals(jac, resid, n, 2)
    ss_tot = float(((y - y.mean()) ** 2).sum())
    return {"slope": float(coef[0]), "slope_ci": slope_ci, "intercept": float(coef[1]),
            "intercept_ci": intercept_ci, "r2": 1 - rss / ss_tot if ss_tot > 0 else 1.0,
            **_summary(resid, n, 2, rss)}


def _golden(f, lo, hi, iterations=200):
    """Minimum of a unimodal f on [lo, hi] by golden-section search."""
    g = (math.sqrt(5) - 1) / 2
    a, b = lo, hi
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(iterations):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = f(d)
    return 0.5 * (a + b)


def _profile_fit(basis, grid, y):
    """y = A basis(theta): A by linear least squares at each theta (the profile), theta by a
    grid then golden section between the grid points around the best. Returns (A, theta)."""
    def rss_and_a(theta):
        g = basis(theta)
        gg = float(g @ g)
        a = float(g @ y) / gg if gg > 0 else 0.0
        r = y - a * g
        return float(r @ r), a
    values = [rss_and_a(t)[0] for t in grid]
    k = int(np.argmin(values))
    lo, hi = grid[max(k - 1, 0)], grid[min(k + 1, len(grid) - 1)]
    theta = _golden(lambda t: rss_and_a(t)[0], lo, hi)
    return rss_and_a(theta)[1], theta


def power_fit(x, y):
    """Least squares y = A x^n on x > 0; the exponent n and prefactor A with 95 %
    half-widths, rms, AICc."""
    x, y = np.asarray(x, float), np.asarray(y, float)
    keep = x > 0
    x, y = x[keep], y[keep]
    n = len(x)
    if n < 3 or np.ptp(x) == 0:
        return None
    a, e = _profile_fit(lambda t: x ** t, np.linspace(-3.0, 4.0, 701), y)
    pred = a * x ** e
    jac = np.column_stack([x ** e, pred * np.log(x)])
    resid = y - pred
    (a_ci, e_ci), rss = _intervals(jac, resid, n, 2)
    return {"exponent": float(e), "exponent_ci": e_ci, "prefactor": float(a), "prefactor_ci": a_ci,
            "x_min": float(x.min()), "x_max": float(x.max()), **_summary(resid, n, 2, rss)}


def poncelet_fit(v, d):
    """Least squares d = A ln(1 + B v^2); A [m], B [s^2/m^2] with 95 % half-widths, rms, AICc.
    B is searched over 1e-9 .. 1e3 (log grid, then golden section in log B)."""
    v, d = np.asarray(v, float), np.asarray(d, float)
    n = len(v)
    if n < 3 or np.ptp(v) == 0:
        return None
    a, log_b = _profile_fit(lambda t: np.log1p(10.0 ** t * v ** 2), np.linspace(-9.0, 3.0, 1201), d)
    b = 10.0 ** log_b
    g = np.log1p(b * v ** 2)
    jac = np.column_stack([g, a * v ** 2 / (1 + b * v ** 2)])
    resid = d - a * g
    (a_ci, b_ci), rss = _intervals(jac, resid, n, 2)
    return {"A": float(a), "A_ci": a_ci, "B": float(b), "B_ci": b_ci, **_summary(resid, n, 2, rss)}


def compare_models(fits):
    """{name: fit} (each with "aicc") -> ranking by AICc with Akaike weights
    w_i = exp(-delta_i / 2) / sum_j exp(-delta_j / 2), and the verdict: the best model is
    significantly better only if every other lies more than DELTA_AICC_SIGNIFICANT above it."""
    scored = {k: f["aicc"] for k, f in fits.items() if f and math.isfinite(f.get("aicc", float("nan")))}
    if len(scored) < 2:
        return None
    best = min(scored, key=scored.get)
    delta = {k: a - scored[best] for k, a in scored.items()}
    raw = {k: math.exp(-0.5 * dl) for k, dl in delta.items()}
    total = sum(raw.values())
    runner_up = min((dl, k) for k, dl in delta.items() if k != best)
    significant = runner_up[0] > DELTA_AICC_SIGNIFICANT
    return {"best": best, "delta_aicc": delta, "weights": {k: w / total for k, w in raw.items()},
            "runner_up": runner_up[1], "significant": significant,
            "verdict": (f"{best} fits best (next: {runner_up[1]}, ΔAICc = {runner_up[0]:.1f} > "
                        f"{DELTA_AICC_SIGNIFICANT:g}): significant" if significant else
                        f"{best} and {runner_up[1]} are not told apart (ΔAICc = {runner_up[0]:.1f} "
                        f"<= {DELTA_AICC_SIGNIFICANT:g}): not significant")}


def pairs_needed(mean, sd, tolerance=0.05, most=10000):
    """The fewest pairs n >= 2 whose 95 % interval, mean +- t_{0.975, n-1} sd / sqrt(n), would
    lie within +-tolerance if more pairs kept this mean and spread: a plan for the next
    seeds, not a result. None where |mean| >= tolerance (a shift no count of pairs removes)
    or more than `most` would be needed."""
    if not (math.isfinite(mean) and math.isfinite(sd)) or abs(mean) >= tolerance:
        return None
    for n in range(2, most + 1):
        if abs(mean) + t975(n - 1) * sd / math.sqrt(n) <= tolerance:
            return n
    return None


def paired_relative_difference(reference, other, tolerance=0.05):
    """Per pair (same seed) r_i = (other_i - reference_i) / reference_i; the mean, its 95 %
    half-width t_{0.975, n-1} s / sqrt(n), whether the interval lies within +-tolerance, and
    the pairs that would fit it there at this mean and spread (pairs_needed)."""
    ref, oth = np.asarray(reference, float), np.asarray(other, float)
    keep = np.isfinite(ref) & np.isfinite(oth) & (ref != 0)
    r = (oth[keep] - ref[keep]) / ref[keep]
    n = len(r)
    if n < 2:
        return {"n": n, "mean": float(r.mean()) if n else float("nan"), "ci": float("nan"), "passes": False,
                "pairs_needed": None}
    mean, sd = float(r.mean()), float(r.std(ddof=1))
    ci = float(t975(n - 1) * sd / math.sqrt(n))
    return {"n": n, "mean": mean, "ci": ci, "low": mean - ci, "high": mean + ci,
            "passes": bool(abs(mean) + ci <= tolerance), "pairs_needed": pairs_needed(mean, sd, tolerance)}


def mean_se(values):
    a = np.asarray(values, float)
    a = a[np.isfinite(a)]
    if len(a) == 0:
        return float("nan"), float("nan"), 0
    se = a.std(ddof=1) / math.sqrt(len(a)) if len(a) > 1 else 0.0
    return float(a.mean()), float(se), len(a)


def paired_log_exponent(x_ref, x_other, reference, other):
    """The exponent n of y ~ x^n from pairs measured at two values of x on the same seed:
    n_i = ln(other_i / reference_i) / ln(x_other / x_ref), over the pairs where both are
    positive; the mean, its 95 % half-width t_{0.975, n-1} s / sqrt(n), and the count."""
    ref, oth = np.asarray(reference, float), np.asarray(other, float)
    keep = np.isfinite(ref) & np.isfinite(oth) & (ref > 0) & (oth > 0)
    n_i = np.log(oth[keep] / ref[keep]) / math.log(x_other / x_ref)
    n = len(n_i)
    if n < 2:
        return {"n": n, "mean": float(n_i.mean()) if n else float("nan"), "ci": float("nan")}
    mean = float(n_i.mean())
    ci = float(t975(n - 1) * n_i.std(ddof=1) / math.sqrt(n))
    return {"n": n, "mean": mean, "ci": ci, "low": mean - ci, "high": mean + ci}


def welch_difference(reference, other):
    """The difference of the means, mean(other) - mean(reference), of two independent samples
    (two sweeps on different beds: nothing pairs their runs), with Welch's standard error
    sqrt(s_r^2 / n_r + s_o^2 / n_o) and 95 % half-width t_{0.975, nu} se, nu the
    Welch-Satterthwaite degrees of freedom rounded down; `relative` and `relative_ci` are
    both divided by mean(reference) (its own uncertainty left out)."""
    ref, oth = np.asarray(reference, float), np.asarray(other, float)
    ref, oth = ref[np.isfinite(ref)], oth[np.isfinite(oth)]
    if len(ref) < 2 or len(oth) < 2:
        return {"n_reference": len(ref), "n_other": len(oth), "difference": float("nan"),
                "ci": float("nan"), "relative": float("nan"), "relative_ci": float("nan")}
    vr, vo = ref.var(ddof=1) / len(ref), oth.var(ddof=1) / len(oth)
    se = math.sqrt(vr + vo)
    dof = (vr + vo) ** 2 / (vr ** 2 / (len(ref) - 1) + vo ** 2 / (len(oth) - 1)) if se > 0 else float("inf")
    half = t975(int(dof)) * se if math.isfinite(dof) else 1.959964 * se
    difference = float(oth.mean() - ref.mean())
    base = float(ref.mean())
    return {"n_reference": len(ref), "n_other": len(oth), "difference": difference, "se": se,
            "dof": dof, "ci": half, "low": difference - half, "high": difference + half,
            "relative": difference / base if base else float("nan"),
            "relative_ci": half / abs(base) if base else float("nan")}
