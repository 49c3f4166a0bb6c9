#!/usr/bin/env python3
"""The scale benchmark's records and summary (bench/scale.sh runs it).

  scale_report.py record NAME MESH RUN PEAK_KB REPORT.json   -> one JSON line on stdout
  scale_report.py summarize RUNS.jsonl OUT_DIR               -> OUT_DIR/scale.md, OUT_DIR/scale.png

Stages are the report's stage_seconds (read, validate, segment, parameterize, pack, measure, write)
and the segmenter's own figures, summed over the components (AGD, Reeb graph, genus reduction
without its Reeb graphs, feature identification, patch creation). Slopes are least-squares fits of
log(seconds) against log(faces) over each series' sizes, from the medians.
"""
import json
import math
import statistics
import sys
from collections import defaultdict

# (column, where it comes from); "segment:KEY" sums KEY over the segmentation entries.
STAGES = [
    ("read", "read"),
    ("validate", "validate"),
    ("agd", "segment:seconds_agd"),
    ("reeb_graph", "segment:seconds_reeb_graph"),
    ("genus_reduction", "segment:seconds_genus_reduction"),
    ("feature_identification", "segment:seconds_feature_identification"),
    ("patch_creation", "segment:seconds_patch_creation"),
    ("segment", "segment"),
    ("parameterize", "parameterize"),
    ("pack", "pack"),
    ("measure", "measure"),
    ("write", "write"),
    ("total", "total"),
]


def record(name, mesh, run, peak_kb, report_path):
    report = json.load(open(report_path))
    stages = report["stage_seconds"]
    segments = report.get("segmentation", [])
    out = {"mesh": name, "file": mesh, "run": int(run), "faces": report["input"]["triangles"],
           "peak_mb": int(peak_kb) / 1024.0, "charts": report["charts"],
           "gl_mean_E": report["stretch"]["gl_mean_E"], "flipped": report["stretch"].get("flipped"),
           "largest_chart_seconds": max((c["seconds"] for c in report["parameterize_charts"]), default=0.0),
           "largest_chart_faces": max((c["faces"] for c in report["parameterize_charts"]), default=0)}
    for column, source in STAGES:
        if source.startswith("segment:"):
            key = source.split(":", 1)[1]
            out[column] = sum(s.get(key, 0.0) for s in segments)
        else:
            out[column] = stages.get(source, 0.0)
    # The Reeb graphs are built inside genus reduction: report the rest of it on its own.
    out["genus_reduction"] -= out["reeb_graph"]
    # The pipeline's total ends before the OBJ is written: the run's total includes writing.
    out["total"] += out["write"]
    print(json.dumps(out))


def series_of(name):
    return name.split("_")[0]


def slope(points):
    """Least-squares slope of log y against log x; None with fewer than two usable points."""
    points = [(math.log(x), math.log(y)) for x, y in points if x > 0 and y > 0]
    if len(points) < 2:
        return None
    mx = statistics.fmean(p[0] for p in points)
    my = statistics.fmean(p[1] for p in points)
    sxx = sum((p[0] - mx) ** 2 for p in points)
    return sum((p[0] - mx) * (p[1] - my) for p in points) / sxx if sxx > 0 else None


def summarize(runs_path, out_dir):
    runs = [json.loads(line) for line in open(runs_path) if line.strip()]
    by_mesh = defaultdict(list)
    for r in runs:
        by_mesh[r["mesh"]].append(r)
    columns = [c for c, _ in STAGES] + ["peak_mb", "largest_chart_seconds"]
    medians = {}
    for mesh, rs in by_mesh.items():
        m = {c: statistics.median(r[c] for r in rs) for c in columns}
        m.update(faces=rs[0]["faces"], runs=len(rs), charts=rs[0]["charts"], gl=rs[0]["gl_mean_E"],
                 largest=rs[0]["largest_chart_faces"], series=series_of(mesh))
        medians[mesh] = m
    order = sorted(medians, key=lambda k: (medians[k]["series"], medians[k]["faces"]))
    lines = ["| mesh | faces | runs | charts (largest) | GL | " + " | ".join(c for c, _ in STAGES) +
             " | peak MB |", "|" + "---|" * (len(STAGES) + 6)]
    for mesh in order:
        m = medians[mesh]
        lines.append(f"| {mesh} | {m['faces']} | {m['runs']} | {m['charts']} ({m['largest']}) | {m['gl']:.4f} | " +
                     " | ".join(f"{m[c]:.2f}" for c, _ in STAGES) + f" | {m['peak_mb']:.0f} |")
    lines += ["", "Log-log slopes (seconds against faces, over each series' sizes):", "",
              "| series | " + " | ".join(c for c, _ in STAGES) + " |", "|" + "---|" * (len(STAGES) + 1)]
    for series in sorted({m["series"] for m in medians.values()}):
        meshes = [k for k in order if medians[k]["series"] == series]
        cells = []
        for c, _ in STAGES:
            s = slope([(medians[k]["faces"], medians[k][c]) for k in meshes])
            cells.append("–" if s is None else f"{s:.2f}")
        lines.append(f"| {series} | " + " | ".join(cells) + " |")
    table = "\n".join(lines) + "\n"
    with open(f"{out_dir}/scale.md", "w") as f:
        f.write(table)
    print(table)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("scale_report.py: no matplotlib (apt-get install python3-matplotlib): no plot", file=sys.stderr)
        return
    plotted = ["read", "validate", "agd", "reeb_graph", "genus_reduction", "feature_identification",
               "patch_creation", "parameterize", "pack", "measure", "write", "total"]
    all_series = sorted({m["series"] for m in medians.values()})
    fig, axes = plt.subplots(1, len(all_series), figsize=(6 * len(all_series), 5), squeeze=False)
    for axis, series in zip(axes[0], all_series):
        meshes = [k for k in order if medians[k]["series"] == series]
        faces = [medians[k]["faces"] for k in meshes]
        for i, c in enumerate(plotted):
            # A stage that did not run (0 s: no handle to cut) has no point on a log scale.
            points = [(f, medians[k][c]) for f, k in zip(faces, meshes) if medians[k][c] > 0]
            if not points:
                continue
            colour = "black" if c == "total" else plt.cm.tab20(i / len(plotted))
            axis.plot([p[0] for p in points], [p[1] for p in points], marker="o",
                      linewidth=2.5 if c == "total" else 1.2, color=colour, label=c)
        axis.set_xscale("log")
        axis.set_yscale("log")
        axis.set_xlabel("faces")
        axis.set_ylabel("seconds (median)")
        axis.set_title(f"{series}: featureatlas unwrap, image error off")
        axis.grid(True, which="both", alpha=0.3)
    axes[0][-1].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(f"{out_dir}/scale.png", dpi=90)


if __name__ == "__main__":
    if len(sys.argv) == 7 and sys.argv[1] == "record":
        record(*sys.argv[2:])
    elif len(sys.argv) == 4 and sys.argv[1] == "summarize":
        summarize(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
