#!/bin/bash
# One element of a Slurm job array that runs a marsupial campaign (docs/campaigns.md): element E
# runs the tasks E*K to E*K+K-1 of C.yaml, the last range clipped to the campaign's last task.
#   n=$(marsupial campaign list C.yaml --data D | awk 'NR == 1 {print $1}')   # task count
#   K=1
#   sbatch --array=0-$(((n + K - 1) / K - 1)) campaign.sbatch C.yaml OUT $K --data D
#SBATCH --job-name=marsupial-campaign
#SBATCH --cpus-per-task=1
#SBATCH --mem=5G
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
if (($# < 3)); then
  echo "usage: sbatch --array=0-M campaign.sbatch C.yaml OUT K [--data D]" >&2
  exit 2
fi
campaign=$1
out=$2
per_element=$3
shift 3
: "${SLURM_ARRAY_TASK_ID:?is not set: submit the script as a job array (sbatch --array=0-M)}"
n=$(marsupial campaign list "$campaign" "$@" | awk 'NR == 1 {print $1}')
first=$((SLURM_ARRAY_TASK_ID * per_element))
last=$((first + per_element - 1))
((last < n)) || last=$((n - 1))
echo "array element $SLURM_ARRAY_TASK_ID on $(hostname): tasks $first-$last of $n"
marsupial campaign run-task "$campaign" "$@" --index "$first-$last" -o "$out"
