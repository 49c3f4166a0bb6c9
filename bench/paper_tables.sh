#!/usr/bin/env bash
# Runs the experiment suites behind bench/RESULTS.md and renders their tables as Markdown:
#   table1  (configs/table1.yaml)     every shared mesh, or the --match selection
#   table2  (configs/table2.yaml)     the paper's models: Sander-guided against GL-guided
#   ablations (configs/ablations.yaml) one change at a time against the paper configuration
# Usage: bash bench/paper_tables.sh [OUT_DIR] [--table1-match REGEX] [--timeout S]
# Results: OUT_DIR/{table1,table2,ablations}.jsonl and .md (default OUT_DIR bench/out/tables).
set -euo pipefail
cd "$(dirname "$0")/.."
out=bench/out/tables
table1_match='.'
timeout=900
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then out="$1"; shift; fi
while [ $# -gt 0 ]; do
  case "$1" in
    --table1-match) table1_match="$2"; shift 2 ;;
    --timeout) timeout="$2"; shift 2 ;;
    *) echo "paper_tables.sh: unknown option $1" >&2; exit 1 ;;
  esac
done
cli=build/apps/featureatlas
[ -x "$cli" ] || bash scripts/build.sh
paper_models='^(bunny|cow|dinosaur_4k|dragon|buddha|rabbit_lowpoly)\.'
mkdir -p "$out"
run() {  # name match
  "$cli" bench "configs/$1.yaml" --match "$2" --timeout "$timeout" --out "$out/$1.jsonl" --overwrite
  "$cli" table "$out/$1.jsonl" -o "$out/$1.md"
}
run table1 "$table1_match"
run table2 "$paper_models"
run ablations '.'
"$cli" table "$out/table2.jsonl" --layout summary -o "$out/table2_summary.md"
echo "paper_tables.sh: tables in $out/*.md" >&2
