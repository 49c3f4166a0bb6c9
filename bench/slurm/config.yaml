# Snakemake profile for a Slurm cluster (Snakemake 7.19+ built-in Slurm support):
#   snakemake -s bench/Snakefile --profile bench/slurm --config experiment=configs/table1.yaml
# Set the account and partition of your site below (or override with --default-resources).
# Snakemake 8+ moved Slurm into snakemake-executor-plugin-slurm: replace `slurm: true` by
# `executor: slurm` there.
slurm: true
jobs: 100
latency-wait: 60
keep-going: true
rerun-incomplete: true
default-resources:
  - slurm_account=YOUR_ACCOUNT
  - slurm_partition=YOUR_PARTITION
  - runtime=65
  - mem_mb=4000
