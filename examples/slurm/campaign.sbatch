#!/usr/bin/env bash
# One shard of a quad_sim campaign per array task:
#   sbatch --array=0-$((K-1)) --export=ALL,CAMPAIGN=campaign.toml,OUT_DIR=results campaign.sbatch
# QUAD_SIM (default: quad_sim on the PATH) runs it. A requeued or restarted task resumes from the
# rows its killed run left (OUT.partial), so no finished flight is flown twice.
#SBATCH --job-name=quadsmc-campaign
#SBATCH --cpus-per-task=2
#SBATCH --output=campaign-%A_%a.log
set -euo pipefail
: "${CAMPAIGN:?set CAMPAIGN to the campaign file}"
QUAD_SIM=${QUAD_SIM:-quad_sim}
OUT_DIR=${OUT_DIR:-results}
shard=${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=0-(K-1)}
shards=${SLURM_ARRAY_TASK_COUNT:?run as an array job}
mkdir -p "$OUT_DIR"
out="$OUT_DIR/shard_${shard}of${shards}.csv"
resume=()
[ -f "$out.partial" ] && resume=(--resume)
exec "$QUAD_SIM" campaign "$CAMPAIGN" --shard "$shard/$shards" --threads "${SLURM_CPUS_PER_TASK:-0}" \
  --out "$out" "${resume[@]}"
