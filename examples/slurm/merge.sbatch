#!/usr/bin/env bash
# The campaign's merge and report, after every shard (submit.sh makes it depend on the array):
#   sbatch --dependency=afterok:JOB --export=ALL,OUT_DIR=results merge.sbatch
#SBATCH --job-name=quadsmc-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=merge-%j.log
set -euo pipefail
QUAD_SIM=${QUAD_SIM:-quad_sim}
OUT_DIR=${OUT_DIR:-results}
exec "$QUAD_SIM" merge --out "$OUT_DIR/merged.csv" --report "$OUT_DIR/report" "$OUT_DIR"/shard_*of*.csv
