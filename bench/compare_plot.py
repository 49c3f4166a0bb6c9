#!/usr/bin/env python3
"""Per-mesh paired differences of the compare layout, as a PNG.

  featureatlas table RESULTS.jsonl --layout compare --baseline VARIANT --format csv -o compare.csv
  /usr/bin/python3 bench/compare_plot.py compare.csv compare.png [FIGURE ...]

Reads the second table of the CSV (model, variant, then one "<figure> difference (%)" column per
figure) and draws one panel per figure: for every mesh a bar per variant, the variant's median
minus the baseline's in percent of the baseline (below zero: the variant is lower). FIGURE names
the figures to draw (default: image error 128 and 256, GL mean E, Sander L2, packing).
"""
import csv
import io
import sys

DEFAULT_FIGURES = ["image error 128", "image error 256", "GL mean E", "Sander L2", "packing"]
SUFFIX = " difference (%)"


def paired_table(path):
    """The rows of the block whose header is model, variant, ... difference (%)."""
    with open(path) as f:
        blocks = f.read().split("\n\n")
    for block in blocks:
        rows = list(csv.reader(io.StringIO(block.strip() + "\n")))
        if rows and rows[0][:2] == ["model", "variant"] and rows[0][-1].endswith(SUFFIX):
            return rows[0], rows[1:]
    sys.exit(f"compare_plot.py: {path} has no table of paired differences (is it --layout compare --format csv?)")


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    header, rows = paired_table(argv[1])
    wanted = argv[3:] or DEFAULT_FIGURES
    columns = {name[: -len(SUFFIX)]: i for i, name in enumerate(header) if name.endswith(SUFFIX)}
    for name in wanted:
        if name not in columns:
            sys.exit(f"compare_plot.py: no figure '{name}'; the table has: {', '.join(columns)}")
    figures = [name for name in wanted if any(row[columns[name]] for row in rows)]
    if not figures:
        sys.exit("compare_plot.py: none of the figures has a value")
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    models = list(dict.fromkeys(row[0] for row in rows))
    variants = list(dict.fromkeys(row[1] for row in rows))
    width = 0.8 / len(variants)
    fig, axes = plt.subplots(len(figures), 1, figsize=(max(6, 1.1 * len(models) + 2), 2.6 * len(figures)),
                             squeeze=False)
    for axis, name in zip(axes[:, 0], figures):
        for k, variant in enumerate(variants):
            xs, ys = [], []
            for row in rows:
                if row[1] == variant and row[columns[name]]:
                    xs.append(models.index(row[0]) + (k - (len(variants) - 1) / 2) * width)
                    ys.append(float(row[columns[name]]))
            axis.bar(xs, ys, width=width, label=variant, color=plt.cm.tab10(k))
        axis.axhline(0.0, color="black", linewidth=0.8)
        axis.set_xticks(range(len(models)))
        axis.set_xticklabels(models)
        axis.set_ylabel("difference (%)")
        axis.set_title(f"{name}: variant against baseline, per mesh (median over runs)")
        axis.grid(True, axis="y", alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(argv[2], dpi=90)


if __name__ == "__main__":
    main(sys.argv)
