#!/usr/bin/env python3
""""Optimized for" against "measured in", from a results file of configs/metric_matrix.yaml
(featureatlas bench): a Markdown table with a row per variant (the metric minimized), a column per
metric of quality.stretch_metrics, each cell the mean over the models of the area-weighted mean
figure, and per column the row that is lowest in it marked in bold.

  metric_matrix.py RESULTS.jsonl [STATISTIC]    # STATISTIC: mean (default), rms, p95, max
"""
import json
import sys
from collections import defaultdict


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    statistic = sys.argv[2] if len(sys.argv) == 3 else "mean"
    cells = defaultdict(list)  # (variant, measured) -> per-model figures
    variants, measured, models = [], [], set()
    with open(sys.argv[1]) as results:
        for line in results:
            record = json.loads(line)
            if record.get("status") != "ok":
                sys.exit(f"{sys.argv[1]}: run {record.get('run')} is {record.get('status')}; rerun it first")
            metrics = record["report"]["stretch"]["metrics"]
            if record["variant"] not in variants:
                variants.append(record["variant"])
            models.add(record["model"])
            for name, figures in metrics.items():
                if name not in measured:
                    measured.append(name)
                cells[(record["variant"], name)].append(figures[statistic])
    for key, values in cells.items():
        if len(values) != len(models):
            sys.exit(f"{sys.argv[1]}: {key[0]} measured in {key[1]} on {len(values)} of {len(models)} models")
    mean = {key: sum(values) / len(values) for key, values in cells.items()}
    best = {name: min(variants, key=lambda v: mean[(v, name)]) for name in measured}
    print(f"{statistic} over {len(models)} models ({', '.join(sorted(models))}); rows: minimized, columns: measured\n")
    print("| minimized \\ measured | " + " | ".join(measured) + " |")
    print("|---" * (len(measured) + 1) + "|")
    for variant in variants:
        row = []
        for name in measured:
            text = f"{mean[(variant, name)]:.4g}"
            row.append(f"**{text}**" if best[name] == variant else text)
        print(f"| {variant} | " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
