# Shared by the tests of docs/campaigns.md's launcher recipes (sourced): the paths, the commands
# of a documented block, and the comparison of a merged table with the reference `-j 1` run's.
# The caller sets binary_dir and source_dir and runs under `set -euo pipefail`.

# shellcheck shell=bash
: "${binary_dir:?}" "${source_dir:?}"
campaign_file=$source_dir/tests/campaign/small_campaign.yaml
campaigns_doc=$source_dir/docs/campaigns.md
reference_dir=$binary_dir/test_scratch/campaign_reference
export PATH=$binary_dir/cli:$PATH

fail() {
  echo "$(basename "$0"): error: $*" >&2
  exit 1
}

# The lines of the ```sh block that follows the line `marker` in docs/campaigns.md.
doc_block() {
  local marker=$1 block
  block=$(awk -v marker="$marker" '
    $0 == marker { found = 1; next }
    found && !inside && /^```/ { inside = 1; next }
    inside && /^```$/ { exit }
    inside { print }' "$campaigns_doc")
  [ -n "$block" ] || fail "$campaigns_doc: no code block after the line '$marker'"
  printf '%s\n' "$block"
}

# A folder `dir` made afresh as a recipe expects its working folder: C.yaml (the small campaign)
# and D, a data folder with no maps (the campaign names built-in worlds only).
make_recipe_folder() {
  local dir=$1
  rm -rf "$dir"
  mkdir -p "$dir/D/maps" "$dir/D/scenarios"
  cp "$campaign_file" "$dir/C.yaml"
}

# The task count of the small campaign.
task_count() {
  marsupial campaign list "$campaign_file" | awk 'NR == 1 {print $1}'
}

# Checks that `dir` holds one result.json per task and merges to the reference run's table.
check_against_reference() {
  local dir=$1 n results
  n=$(task_count)
  [ -f "$reference_dir/results.csv" ] ||
    fail "$reference_dir/results.csv is missing (ctest's fixture campaign_reference_run makes it)"
  results=$(find "$dir/tasks" -name result.json | wc -l)
  ((results == n)) || fail "$dir: $results result.json files for $n tasks"
  python3 "$source_dir/tests/campaign/same_results.py" "$reference_dir/results.csv" \
    "$dir/results.csv" "$n" || fail "$dir/results.csv differs from the -j 1 run's"
}
