#!/usr/bin/env bash
# Submits a campaign as K shards and its merge:   submit.sh CAMPAIGN.toml K [OUT_DIR]
# Extra sbatch options (a partition, an account) go in SBATCH_EXTRA, e.g. SBATCH_EXTRA="-p long".
set -euo pipefail
campaign=$1 shards=$2 out=${3:-results}
here=$(cd "$(dirname "$0")" && pwd)
array=$(sbatch --parsable ${SBATCH_EXTRA:-} --array=0-$((shards - 1)) \
  --export=ALL,CAMPAIGN="$campaign",OUT_DIR="$out" "$here/campaign.sbatch")
merge=$(sbatch --parsable ${SBATCH_EXTRA:-} --dependency=afterok:"${array%%;*}" \
  --export=ALL,OUT_DIR="$out" "$here/merge.sbatch")
echo "shards: job $array (array 0-$((shards - 1))), merge: job $merge; results in $out/"
