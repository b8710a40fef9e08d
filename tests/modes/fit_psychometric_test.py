#!/usr/bin/python3
"""tools/fit_psychometric.py reaches the maximum likelihood within its own bounds.

Twenty simulated sessions (`rubble perceive --headless --simulate-observer`, one condition of the
shipped experiment, a seed each) are fitted as the tool fits them; no point of a dense grid over
the fit's whole box (threshold, slope, lapse, the bounds included) may have a lower negative
log-likelihood than the fit. The fit this replaced (L-BFGS-B from six starts, all at lapse 0.02)
stopped short in one of these 20 (seed 3: NLL 41.663 where 41.400 lies at the lapse's bound).

    fit_psychometric_test.py RUBBLE_BINARY SOURCE_DIR
"""
import importlib.util
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

TOLERANCE = 1e-6  # in NLL units: the fit's own convergence, far below a basin's gap (0.2 or more)


def load_tool(source_dir):
    spec = importlib.util.spec_from_file_location("fit_psychometric", os.path.join(source_dir, "tools", "fit_psychometric.py"))
    tool = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(tool)
    return tool


def dense_grid_best(tool, data):
    """The lowest NLL over 300 thresholds x 150 slopes (log-spaced) x 25 lapses, bounds included."""
    ts = np.geomspace(*tool.T_BOUNDS, 300)
    bs = np.geomspace(*tool.B_BOUNDS, 150)
    tt, bb = np.meshgrid(ts, bs, indexing="ij")
    best = (np.inf, None)
    for lapse in np.linspace(*tool.LAPSE_BOUNDS, 25):
        values = tool.nll(data, tt, bb, np.full_like(tt, lapse))
        i = np.unravel_index(np.argmin(values), values.shape)
        if values[i] < best[0]:
            best = (float(values[i]), (float(tt[i]), float(bb[i]), float(lapse)))
    return best


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    rubble, source = argv[1], argv[2]
    tool = load_tool(source)
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=0")
    failures = 0
    with tempfile.TemporaryDirectory(prefix="rubble-fit-test-") as tmp:
        with open(os.path.join(source, "assets", "experiments", "refinement.json")) as f:
            experiment = json.load(f)
        experiment["scene"] = os.path.join(source, "assets", "scenes", "teapot.json")
        experiment["conditions"] = experiment["conditions"][:1]
        experiment_path = os.path.join(tmp, "one.json")
        with open(experiment_path, "w") as f:
            json.dump(experiment, f)
        for seed in range(1, 21):
            # Half the observers as in the report, half shallower with more lapses.
            observer = "threshold=9,slope=3,lapse=0.02" if seed <= 10 else "threshold=6,slope=2,lapse=0.05"
            out = os.path.join(tmp, f"s{seed}")
            run = subprocess.run([rubble, "perceive", "--experiment", experiment_path, "--participant", f"S{seed}",
                                  "--seed", str(seed), "--out", out, "--headless", "--simulate-observer",
                                  f"{observer},seed={seed}"], env=env, capture_output=True, text=True)
            if run.returncode != 0:
                print(f"seed {seed}: rubble perceive failed ({run.returncode}):\n{run.stdout}{run.stderr}")
                return 1
            results = tool.analyse(tool.read_trials(out), 0, np.random.default_rng(1))
            for condition, r in results.items():
                d, k, (t, b, lapse) = r["_data"]
                data = tool.levels(d, k)
                fitted = float(tool.nll(data, t, b, lapse))
                grid, at = dense_grid_best(tool, data)
                inside = (tool.T_BOUNDS[0] <= t <= tool.T_BOUNDS[1] and tool.B_BOUNDS[0] <= b <= tool.B_BOUNDS[1]
                          and tool.LAPSE_BOUNDS[0] <= lapse <= tool.LAPSE_BOUNDS[1])
                ok = inside and grid >= fitted - TOLERANCE
                failures += not ok
                print(f"{'ok  ' if ok else 'FAIL'} seed {seed:2d} {condition}: {len(d)} trials, fit NLL {fitted:.6f} "
                      f"(T {t:.3f}, B {b:.3f}, lapse {lapse:.4f}); dense grid best {grid:.6f} at "
                      f"(T {at[0]:.3f}, B {at[1]:.3f}, lapse {at[2]:.4f})")
    print(f"{failures} of 20 sessions where a grid point beats the fit" if failures else "the fit reaches the grid's maximum in all 20 sessions")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
