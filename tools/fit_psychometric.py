#!/usr/bin/python3
"""Fits a psychometric function to a perception session's trials.csv (rubble perceive).

Per condition, over every counted trial (catch and excluded trials left out), a Weibull with
guess rate 0.5, p(D) = 0.5 + (0.5 - lapse/2) * (1 - 2^(-(D/T)^B)), is fitted by maximum
likelihood with the lapse rate within [0, 0.06] (Wichmann and Hill 2001). T is then the delay
at 75 % correct when lapse = 0; the reported threshold is the delay where the fitted curve
crosses 75 %. A bootstrap over trials (resampled with replacement) gives its 95 % interval. The
mean of the last six reversals of each staircase is a cross-check, and catch-trial accuracy
(expected near 50 %) shows whether the participant answered from the stimulus.

  tools/fit_psychometric.py DIR [--out PLOT.png] [--json OUT] [--bootstrap N]
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np
from scipy.optimize import minimize

FRAME_MS = 1000.0 / 60.0
LAPSE_MAX = 0.06


def p_correct(d, t, b, lapse):
    d = np.maximum(np.asarray(d, dtype=float), 0.0)
    return 0.5 + (0.5 - lapse / 2.0) * (1.0 - np.exp2(-np.power(d / t, b)))


# The fit's bounds: threshold T (frames), slope B, lapse rate.
T_BOUNDS = (0.05, 600.0)
B_BOUNDS = (0.3, 20.0)
LAPSE_BOUNDS = (0.0, LAPSE_MAX)


def levels(delays, correct):
    """The trials as distinct delays with their trial and correct counts (the likelihood's data)."""
    delays = np.asarray(delays, dtype=float)
    correct = np.asarray(correct, dtype=float)
    d, inverse = np.unique(delays, return_inverse=True)
    return d, np.bincount(inverse).astype(float), np.bincount(inverse, weights=correct)


def nll(data, t, b, lapse):
    """The negative log-likelihood of (t, b, lapse), each a number or an array (broadcast)."""
    d, n, k = data
    t, b, lapse = (np.asarray(x, dtype=float)[..., None] for x in (t, b, lapse))
    p = np.clip(p_correct(d, t, b, lapse), 1e-9, 1 - 1e-9)
    return -np.sum(k * np.log(p) + (n - k) * np.log(1 - p), axis=-1)


def fit(delays, correct):
    """The maximum-likelihood (T, B, lapse) within the bounds.

    The likelihood has more than one basin (a steep curve with lapses against a shallow one
    without), so a local search from one start can stop short. A grid over the whole box (41 T
    and 21 B on log scales, 7 lapses from bound to bound) finds the basins; L-BFGS-B then polishes
    the best grid point and, for the lapse at each bound and midway, the best (T, B) there.
    """
    data = levels(delays, correct)
    tt, bb, ll = np.meshgrid(np.geomspace(*T_BOUNDS, 41), np.geomspace(*B_BOUNDS, 21), np.linspace(*LAPSE_BOUNDS, 7),
                             indexing="ij")
    grid = nll(data, tt, bb, ll)
    # Starts: the best grid point, and the best (T, B) with the lapse at each bound and midway.
    best = np.unravel_index(np.argmin(grid), grid.shape)
    starts = [best]
    for j in (0, grid.shape[2] // 2, grid.shape[2] - 1):
        i = np.unravel_index(np.argmin(grid[:, :, j]), grid.shape[:2])
        starts.append((i[0], i[1], j))
    starts = [(tt[i], bb[i], ll[i]) for i in dict.fromkeys(tuple(int(v) for v in i) for i in starts)]
    t0, b0, l0 = starts[0]

    def objective(x):
        return float(nll(data, math.exp(x[0]), math.exp(x[1]), x[2]))

    bounds = [tuple(math.log(v) for v in T_BOUNDS), tuple(math.log(v) for v in B_BOUNDS), LAPSE_BOUNDS]
    best_x, best_f = np.array([math.log(t0), math.log(b0), l0]), float(grid[best])
    for t, b, lapse in starts:
        r = minimize(objective, [math.log(t), math.log(b), lapse], method="L-BFGS-B", bounds=bounds,
                     options={"ftol": 1e-12, "gtol": 1e-9, "maxiter": 2000})
        if r.fun < best_f:
            best_x, best_f = r.x, float(r.fun)
    t, b = math.exp(best_x[0]), math.exp(best_x[1])
    lapse = float(np.clip(best_x[2], *LAPSE_BOUNDS))
    return min(max(t, T_BOUNDS[0]), T_BOUNDS[1]), min(max(b, B_BOUNDS[0]), B_BOUNDS[1]), lapse


def threshold_75(t, b, lapse):
    """The delay where the fitted curve reaches 75 % correct (T itself when lapse = 0)."""
    top = 0.5 - lapse / 2.0
    f = 0.25 / top
    if f >= 1.0:
        return float("inf")
    return t * (-math.log2(1.0 - f)) ** (1.0 / b)


def read_trials(directory):
    path = os.path.join(directory, "trials.csv")
    if not os.path.isfile(path):
        sys.exit(f"fit_psychometric: {path} not found (run rubble perceive --out {directory} first)")
    with open(path, newline="") as f:
        text = f.read()
    if text and not text.endswith("\n"):  # a line cut off by a kill: not a completed trial
        text = text[: text.rfind("\n") + 1]
    rows = list(csv.DictReader(text.splitlines()))
    if not rows:
        sys.exit(f"fit_psychometric: {path} holds no trials")
    return rows


def last_reversals_mean(rows, count=6):
    values = [float(r["staircase_value"]) for r in rows if r["reversal"] == "1"]
    values = values[-count:]
    return float(np.mean(values)) if values else None


def analyse(rows, bootstrap, rng):
    out = {}
    conditions = sorted({r["condition_id"] for r in rows}, key=lambda c: min(int(r["trial_index"]) for r in rows if r["condition_id"] == c))
    for c in conditions:
        mine = [r for r in rows if r["condition_id"] == c and r["excluded_reason"] == ""]
        test = [r for r in mine if r["is_catch"] == "0"]
        catch = [r for r in mine if r["is_catch"] == "1"]
        d = np.array([float(r["delay_frames_shown"]) for r in test])
        k = np.array([int(r["correct"]) for r in test])
        if len(test) < 5:
            out[c] = {"trials": len(test), "error": "too few trials to fit"}
            continue
        t, b, lapse = fit(d, k)
        thr = threshold_75(t, b, lapse)
        boots = []
        for _ in range(bootstrap):
            i = rng.integers(0, len(d), len(d))
            bt, bb, bl = fit(d[i], k[i])
            boots.append(threshold_75(bt, bb, bl))
        lo, hi = (np.percentile(boots, [2.5, 97.5]).tolist() if boots else [None, None])
        reversal_means = {}
        for s in ("high", "low"):
            m = last_reversals_mean([r for r in mine if r["staircase_id"] == s and r["is_catch"] == "0"])
            reversal_means[s] = m
        present = [v for v in reversal_means.values() if v is not None]
        out[c] = {
            "threshold_frames": thr,
            "threshold_ms": thr * FRAME_MS,
            "ci95": [lo, hi],
            "ci95_ms": [lo * FRAME_MS if lo is not None else None, hi * FRAME_MS if hi is not None else None],
            "slope": b,
            "lapse": lapse,
            "reversal_mean_frames": float(np.mean(present)) if present else None,
            "reversal_mean_frames_per_staircase": reversal_means,
            "trials": len(test),
            "catch_trials": len(catch),
            "catch_accuracy": float(np.mean([int(r["correct"]) for r in catch])) if catch else None,
            "excluded_trials": sum(1 for r in rows if r["condition_id"] == c and r["excluded_reason"] != ""),
            "presentation": test[0]["presentation"],
            "levels": int(test[0]["levels"]),
            "_data": (d, k, (t, b, lapse)),
        }
    return out


def plot(results, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fits = {c: r for c, r in results.items() if "_data" in r}
    n = len(fits)
    cols = min(n, 3)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows), squeeze=False)
    for ax, (c, r) in zip(axes.flat, fits.items()):
        d, k, (t, b, lapse) = r["_data"]
        levels = np.unique(d)
        for v in levels:
            sel = d == v
            ax.scatter(v, k[sel].mean(), s=12 + 6 * sel.sum(), color="tab:blue", alpha=0.6, edgecolor="none")
        xs = np.linspace(0, max(d.max(), r["threshold_frames"] * 2, 1.0), 300)
        ax.plot(xs, p_correct(xs, t, b, lapse), color="tab:red", label="ML fit")
        ax.axhline(0.75, color="grey", lw=0.6, ls=":")
        ax.axvline(r["threshold_frames"], color="tab:red", lw=0.8, ls="--")
        if r["ci95"][0] is not None:
            ax.axvspan(r["ci95"][0], r["ci95"][1], color="tab:red", alpha=0.12, label="95 % CI")
        ax.set_title(f"{c}\n75 % at {r['threshold_frames']:.1f} frames ({r['threshold_ms']:.0f} ms)", fontsize=9)
        ax.set_xlabel("delay shown (frames at 60 Hz)")
        ax.set_ylabel("proportion correct")
        ax.set_ylim(0.35, 1.03)
        ax.legend(fontsize=7, loc="lower right")
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir", help="the --out folder of rubble perceive (holds trials.csv)")
    ap.add_argument("--out", help="write a plot of the data and the fits (PNG)")
    ap.add_argument("--json", help="write the results as JSON")
    ap.add_argument("--bootstrap", type=int, default=200, help="bootstrap resamples for the 95 %% interval (default 200)")
    ap.add_argument("--seed", type=int, default=1, help="the bootstrap's seed")
    a = ap.parse_args()
    if a.bootstrap < 0:
        sys.exit("fit_psychometric: --bootstrap must be 0 or more")
    rows = read_trials(a.dir)
    results = analyse(rows, a.bootstrap, np.random.default_rng(a.seed))
    print(f"{'condition':<24} {'trials':>6} {'75% frames':>10} {'ms':>6} {'95% CI (frames)':>17} {'reversals':>9} {'catch':>6}")
    for c, r in results.items():
        if "error" in r:
            print(f"{c:<24} {r['trials']:>6}  {r['error']}")
            continue
        ci = f"[{r['ci95'][0]:.1f}, {r['ci95'][1]:.1f}]" if r["ci95"][0] is not None else "-"
        rev = f"{r['reversal_mean_frames']:.1f}" if r["reversal_mean_frames"] is not None else "-"
        ca = f"{100 * r['catch_accuracy']:.0f} %" if r["catch_accuracy"] is not None else "-"
        print(f"{c:<24} {r['trials']:>6} {r['threshold_frames']:>10.2f} {r['threshold_ms']:>6.0f} {ci:>17} {rev:>9} {ca:>6}")
    if a.out:
        plot(results, a.out)
        print(f"wrote {a.out}")
    if a.json:
        clean = {c: {k: v for k, v in r.items() if not k.startswith("_")} for c, r in results.items()}
        tmp = a.json + ".tmp"
        with open(tmp, "w") as f:
            json.dump({"conditions": clean}, f, indent=2)
            f.write("\n")
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, a.json)
        print(f"wrote {a.json}")


if __name__ == "__main__":
    main()
