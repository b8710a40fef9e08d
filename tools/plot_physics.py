#!/usr/bin/python3
"""Work-precision plot of `rubble bench physics --json OUT`.

One panel per error measure (max penetration, stack drift, energy gain, tunnels) against the
cost (ms per fixed 1/60 s step, median, log scale); one colour and one marker per scenario (by
name, in the order the table lists them), one line style per solver iteration count, each point
labelled with its internal rate; one legend for both. Uses Debian's matplotlib: run with
/usr/bin/python3.

    tools/plot_physics.py physics.json physics.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

# Descriptions of the shipped stability scenarios (rubble::physics::stability_scenarios); any
# other name is shown as it is.
SCENARIOS = {"crate_stack": "crate_stack: stack of 10 crates", "box_pyramid": "box_pyramid: pyramid of 1240 boxes",
             "heavy_on_light": "heavy_on_light: heavy on light 100:1", "blast": "blast: 300 debris"}
COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown", "tab:pink", "tab:olive",
           "tab:cyan", "tab:gray"]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">"]
LINE_STYLES = ["-", "--", ":", "-."]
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
    scenarios = list(dict.fromkeys(r["scenario"] for r in rows))  # the table's order
    iterations = sorted({r["iterations"] for r in rows})
    style = {scen: (COLOURS[i % len(COLOURS)], MARKERS[i % len(MARKERS)]) for i, scen in enumerate(scenarios)}
    dashes = {it: LINE_STYLES[i % len(LINE_STYLES)] for i, it in enumerate(iterations)}
    fig, axes = plt.subplots(2, 2, figsize=(13, 9))
    for ax, (key, label, log_y) in zip(axes.flat, PANELS):
        for scen in scenarios:
            colour, marker = style[scen]
            for it in iterations:
                pts = [r for r in rows if r["scenario"] == scen and r["iterations"] == it and r[key] is not None]
                if not pts:
                    continue
                pts.sort(key=lambda r: r["hz"])
                xs = [r["step_ms_median"] for r in pts]
                ys = [max(r[key], 1e-7) if log_y else r[key] for r in pts]
                ax.plot(xs, ys, marker=marker, color=colour, linestyle=dashes[it], alpha=0.8)
                for r, x, y in zip(pts, xs, ys):
                    ax.annotate(f"{r['hz']}", (x, y), fontsize=6, xytext=(2, 2), textcoords="offset points")
        ax.set_xscale("log")
        if log_y:
            ax.set_yscale("log")
        ax.set_xlabel("ms per 1/60 s step (median)")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
    # One entry per scenario (its colour and marker) and one per iteration count (its line style).
    handles = [Line2D([], [], color=c, marker=m, linestyle="none", label=SCENARIOS.get(s, str(s)))
               for s, (c, m) in style.items()]
    handles += [Line2D([], [], color="black", linestyle=d, label=f"{it} solver iterations") for it, d in dashes.items()]
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 4), fontsize=8)
    peers = ", ".join(f"{p['scene']} {p['hz']} Hz x{p['iterations']}: {p['step_ms_median']:.1f} ms"
                      for p in data.get("peers", []))
    fig.suptitle("Rubble physics work-precision (labels: internal Hz)\n" + peers, fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 0.95))
    fig.savefig(argv[2], dpi=110)
    print(f"wrote {argv[2]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
