#!/usr/bin/env python3
"""The trade-off the distortion and chart budgets control, from a results file of
configs/budgets.yaml (featureatlas bench): per model, charts against GL mean E, and seam length
against image RMS at 256 texels, one point per variant, the paper's Table I figure as a star.

  budget_figure.py RESULTS.jsonl OUT.png
"""
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Table I of the paper (charts, GL mean), for the models of the shared set.
PAPER = {"bunny": (6, 0.23), "cow": (29, 0.28), "dinosaur_4k": (14, 0.25), "dragon": (24, 0.83), "buddha": (28, 1.56)}


def figures(record):
    report = record["report"]
    sizes = report.get("image_error", {}).get("sizes", {})
    return {
        "charts": report["charts"],
        "gl": report["stretch"]["gl_mean_E"],
        "seams": report["seams"]["length_over_sqrt_area"],
        "rms256": sizes.get("256", {}).get("surface_rms"),
        "variant": record["variant"],
    }


def main(results, out):
    runs = defaultdict(list)
    with open(results) as lines:
        for line in lines:
            if not line.strip():
                continue
            record = json.loads(line)
            if record.get("status") == "ok":
                runs[record["model"]].append(figures(record))
    models = [m for m in PAPER if m in runs]
    fig, axes = plt.subplots(2, len(models), figsize=(3.2 * len(models), 6.4), squeeze=False)
    for column, model in enumerate(models):
        points = runs[model]
        top, bottom = axes[0][column], axes[1][column]
        # The paper's pipeline last, so that the budgets that change nothing do not hide it.
        for p in sorted(points, key=lambda p: p["variant"] == "base"):
            colour = "black" if p["variant"] == "base" else ("tab:blue" if "max_stretch" in p["variant"] else "tab:orange")
            if "max_stretch" in p["variant"] and "max_charts" in p["variant"]:
                colour = "tab:green"
            top.scatter(p["charts"], p["gl"], color=colour, s=18)
            if p["rms256"] is not None:
                bottom.scatter(p["seams"], p["rms256"], color=colour, s=18)
        charts, gl = PAPER[model]
        top.scatter([charts], [gl], marker="*", color="red", s=90)
        top.set_title(model)
        top.set_xlabel("charts")
        bottom.set_xlabel("seam length / sqrt(area)")
        if column == 0:
            top.set_ylabel("GL mean E")
            bottom.set_ylabel("image RMS 256")
    handles = [plt.Line2D([], [], color=c, marker=m, linestyle="", markersize=s) for c, m, s in
               [("black", "o", 5), ("tab:blue", "o", 5), ("tab:orange", "o", 5), ("tab:green", "o", 5), ("red", "*", 9)]]
    fig.legend(handles, ["paper's pipeline (no budget)", "max_stretch T", "max_charts N", "T and N", "paper, Table I"],
               loc="lower center", ncol=5, frameon=False)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
