#!/usr/bin/python3
"""Turns `rubble bench octree --json OUT` into PNG plots (Debian's python3-matplotlib).

For each volume, as the 2011 study's Figures 5.2-5.6: build time against depth for the
production octree and the seed baseline, error against run time per depth, and the rotation
adaptation's gaps and overlaps against the angle; and each builder's full build time against
the bandwidth line (one read pass over the volume, evicted from cache and warm, measured in
the same run). Usage:
    tools/plot_octree.py results.json [--out DIR]     (writes DIR/octree-<volume>.png)
"""
import argparse
import json
import os
import sys



def plot_volume(v, out_dir):
    import matplotlib  # only for the plots: --markdown runs without it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 4, figsize=(20, 4.2))
    name = v["name"]
    dims = "x".join(str(d) for d in v["dims"])
    fig.suptitle(f"{name} {dims} ({100 * v['nonempty_fraction']:.1f} % non-empty)")

    depth = [d["depth"] for d in v["per_depth"]]
    ax = axes[0]
    ax.plot(depth, [d["ms"] for d in v["per_depth"]], "o-", label="rubble (pyramid + emit)")
    ax.plot(depth, [d["seed_dfs_ms"] for d in v["per_depth"]], "s--", label="seed-dfs (2011 builder)")
    ax.set_yscale("log")
    ax.set_xlabel("octree depth")
    ax.set_ylabel("build time (ms, log)")
    ax.set_title("build time against depth")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()

    ax = axes[1]
    ms = [max(d["ms"], 1e-4) for d in v["per_depth"]]
    ax.plot(ms, [d["alpha_mae"] for d in v["per_depth"]], "o-", label="alpha MAE")
    ax.plot(ms, [d["misclassified_fraction"] for d in v["per_depth"]], "s-", label="misclassified fraction")
    for d, x in zip(v["per_depth"], ms):
        ax.annotate(str(d["depth"]), (x, d["alpha_mae"]), textcoords="offset points", xytext=(3, 3), fontsize=8)
    # The full-depth tree of each subdivision rule: the exact one is 0, the study's is not.
    for r, marker in zip(v.get("rules", []), ("D", "X")):
        ax.plot([max(r["median_ms"], 1e-4)], [max(r["misclassified_fraction"], 1e-9)], marker, markersize=9,
                label=f"{r['rule']} rule, full depth: {r['misclassified_voxels']} voxels misclassified")
    ax.set_xscale("log")
    ax.set_xlabel("time to build to that depth (ms, log)")
    ax.set_ylabel("error against the full-resolution volume")
    ax.set_title("error against run time (labels: depth)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()

    ax = axes[2]
    if v["rotation"]:
        angle = [r["angle_deg"] for r in v["rotation"]]
        ax.plot(angle, [r["gap_fraction"] for r in v["rotation"]], "o-", label="gaps")
        ax.plot(angle, [r["overlap_fraction"] for r in v["rotation"]], "s-", label="overlaps")
        ax2 = ax.twinx()
        ax2.plot(angle, [r["rebuild_ms"] / max(r["rotate_ms"], 1e-6) for r in v["rotation"]], "k:", label="rebuild / rotate time")
        ax2.set_ylabel("rebuild time / rotate time")
        ax.legend(loc="upper left")
    else:
        ax.text(0.5, 0.5, "rotation not measured\n(volume above 4M voxels)", ha="center", va="center")
    ax.set_xlabel("rotation (degrees)")
    ax.set_ylabel("fraction of the rebuilt octree's voxels")
    ax.set_title("rotating node centres instead of rebuilding")
    ax.grid(True, alpha=0.3)

    ax = axes[3]
    rows = [(b["name"], b["median_ms"]) for b in v["builders"]]
    for b in v["builders"]:
        if "cold_median_ms" in b:
            rows.append((b["name"] + " (cold)", b["cold_median_ms"]))
    ax.barh([n for n, _ in rows], [max(ms, 1e-4) for _, ms in rows], color="tab:blue")
    if "read_pass_ms" in v:
        ax.axvline(v["read_pass_ms"], color="r", linestyle="-",
                   label=f"one read pass from memory: {v['read_pass_ms']:.3f} ms ({v['bandwidth_gbs']:.1f} GB/s)")
        ax.axvline(v["read_pass_warm_ms"], color="r", linestyle=":",
                   label=f"one read pass from cache: {v['read_pass_warm_ms']:.3f} ms")
        ax.legend(loc="lower right", fontsize=8)
    ax.set_xscale("log")
    ax.set_xlabel("full build time (ms, log)")
    ax.set_title("full builds against the bandwidth line")
    ax.grid(True, which="both", axis="x", alpha=0.3)

    fig.tight_layout()
    path = os.path.join(out_dir, f"octree-{name}.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def markdown(data):
    """A summary table per volume, for docs/results.md."""
    lines = []
    for v in data.get("volumes", []):
        dims = "x".join(str(d) for d in v["dims"])
        b = {x["name"]: x for x in v["builders"]}
        r = b["rubble"]
        lines.append(f"### {v['name']} {dims} ({100 * v['nonempty_fraction']:.1f} % non-empty)\n")
        if "read_pass_ms" in v:
            lines.append(f"Read pass over {v['volume_bytes']} bytes: {v['read_pass_ms']:.3f} ms evicted from cache"
                         f" ({v['bandwidth_gbs']:.2f} GB/s), {v['read_pass_warm_ms']:.3f} ms warm.\n")
        lines.append("| builder | threads | median ms | nodes | bytes | rubble is faster by | bandwidth_fraction |")
        lines.append("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
        for x in v["builders"]:
            ratio = x["median_ms"] / r["median_ms"] if r["median_ms"] > 0 else 0
            lines.append(f"| {x['name']} | {x['threads']} | {x['median_ms']:.3f} | {x['nodes']} | {x['bytes']} | {ratio:.1f}x"
                         f" | {x.get('bandwidth_fraction', 0):.3f} |")
            if "cold_median_ms" in x:
                lines.append(f"| {x['name']} (volume evicted first) | {x['threads']} | {x['cold_median_ms']:.3f} | | | |"
                             f" {x['cold_bandwidth_fraction']:.3f} |")
        bpv = r["bytes"] / (v["dims"][0] * v["dims"][1] * v["dims"][2])
        lines.append(f"\nOctree overhead: {bpv:.4f} bytes per voxel.")
        for x in v.get("rules", []):
            lines.append(f"Rule {x['rule']}: full build {x['median_ms']:.3f} ms, {x['nodes']} nodes,"
                         f" {x['misclassified_voxels']} voxels misclassified at full depth"
                         f" ({100 * x['misclassified_fraction']:.4f} %).")
        if "exact_over_study_ms" in v:
            lines.append(f"Exactness costs {v['exact_over_study_ms']:.2f}x the study rule's build time.")
        for c in v["crater"]:
            lines.append(f"Crater r={c['radius']:.0f}: update {c['update_ms']:.4f} ms (pyramid {c['pyramid_update_ms']:.4f} ms"
                         f" + re-emission {c['emit_ms']:.4f} ms) vs full rebuild {c['full_rebuild_ms']:.3f} ms,"
                         f" identical: {'yes' if c['identical'] else 'NO'}"
                         + (f", {c['nodes_written']} nodes written, {c['upload_bytes']} upload bytes."
                            if "upload_bytes" in c else "."))
        for p in v["progressive"]:
            if p["mode"] == "main-thread":
                lines.append(f"Main thread, {p['budget_ms']:.0f} ms budget: first level {p['first_level_ms']:.2f} ms,"
                             f" complete {p['full_ms']:.2f} ms (game time), overrun p99 {p['p99_overrun_ms']:.3f} ms,"
                             f" max {p['max_overrun_ms']:.3f} ms.")
            else:
                lines.append(f"{p['mode']}: first level {p['first_level_ms']:.2f} ms, complete {p['full_ms']:.2f} ms.")
        lines.append("")
    return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("json", help="output of rubble bench octree --json")
    parser.add_argument("--out", default=None, help="directory for the PNGs (default: beside the JSON)")
    parser.add_argument("--markdown", action="store_true", help="print a Markdown summary instead of plotting")
    args = parser.parse_args()
    try:
        with open(args.json) as f:
            data = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"plot_octree: cannot read {args.json}: {e}")
    if args.markdown:
        print(markdown(data))
        return
    out_dir = args.out or os.path.dirname(os.path.abspath(args.json))
    os.makedirs(out_dir, exist_ok=True)
    for v in data.get("volumes", []):
        print(f"plot_octree: wrote {plot_volume(v, out_dir)}")


if __name__ == "__main__":
    main()
