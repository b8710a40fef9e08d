#!/usr/bin/python3
"""Work-precision plot of `rubble bench physics --json OUT`.

One panel per error measure (max penetration, stack drift, energy gain, tunnels) against the
cost (ms per fixed 1/60 s step, median, log scale); one colour per scenario, one marker per
solver iteration count, each point labelled with its internal rate. Uses Debian's matplotlib:
run with /usr/bin/python3.

    tools/plot_physics.py physics.json physics.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SCENARIOS = {1: "1: stack of 10 crates", 2: "2: pyramid 1240 boxes", 3: "3: heavy on light 100:1",
             7: "7: blast of 300 debris"}
COLOURS = {1: "tab:blue", 2: "tab:orange", 3: "tab:green", 7: "tab:red"}
MARKERS = {5: "o", 10: "s", 20: "^"}
PANELS = [("max_penetration_m", "max penetration (m)", True),
          ("stack_drift_m", "drift of the resting structure (m)", True),
          ("energy_gain", "energy gain (fraction of start)", False),
          ("tunnels", "tunnelling events", False)]


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip().splitlines()[-1].strip(), file=sys.stderr)
        return 2
    with open(argv[1]) as f:
        data = json.load(f)
    rows = data["settings"]
    fig, axes = plt.subplots(2, 2, figsize=(13, 9))
    for ax, (key, label, log_y) in zip(axes.flat, PANELS):
        for scen in sorted({r["scenario"] for r in rows}):
            for it in sorted({r["iterations"] for r in rows}):
                pts = [r for r in rows if r["scenario"] == scen and r["iterations"] == it and r[key] is not None]
                if not pts:
                    continue
                pts.sort(key=lambda r: r["hz"])
                xs = [r["step_ms_median"] for r in pts]
                ys = [max(r[key], 1e-7) if log_y else r[key] for r in pts]
                ax.plot(xs, ys, marker=MARKERS.get(it, "x"), color=COLOURS.get(scen, "black"),
                        alpha=0.8, label=f"{SCENARIOS.get(scen, scen)}, {it} it")
                for r, x, y in zip(pts, xs, ys):
                    ax.annotate(f"{r['hz']}", (x, y), fontsize=6, xytext=(2, 2), textcoords="offset points")
        ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        ax.set_xlabel("ms per 1/60 s step (median)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=7)
    peers = ", ".join(f"{p['scene']} {p['hz']} Hz x{p['iterations']}: {p['step_ms_median']:.1f} ms"
                      for p in data.get("peers", []))
    fig.suptitle("Rubble physics work-precision (labels: internal Hz)\n" + peers, fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    fig.savefig(argv[2], dpi=110)
    print(f"wrote {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
