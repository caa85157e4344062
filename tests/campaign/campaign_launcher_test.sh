#!/usr/bin/env bash
# The xargs -P and GNU parallel recipes of docs/campaigns.md, run as the document writes them on
# the small campaign, each merged equal to the reference `campaign run -j 1` of it; with
# `reference`, makes that reference run (ctest's fixture campaign_reference_run).
#
# usage: campaign_launcher_test.sh reference|xargs|parallel BINARY_DIR SOURCE_DIR
set -euo pipefail
launcher=$1
binary_dir=$(cd "$2" && pwd)
source_dir=$(cd "$3" && pwd)
source "$source_dir/tests/campaign/recipe_lib.sh"

if [ "$launcher" = reference ]; then
  rm -rf "$reference_dir"
  marsupial campaign run "$campaign_file" -j 1 -o "$reference_dir"
  exit 0
fi

# The recipe's task count line, the launcher's line and the merge line, run in a fresh folder.
block=$(doc_block '<!-- Run by tests/campaign/campaign_launcher_test.sh. -->')
count_line=$(grep '^n=' <<<"$block") || fail "docs/campaigns.md: the recipe has no 'n=' line"
launcher_line=$(grep "| $launcher " <<<"$block") ||
  fail "docs/campaigns.md: the recipe has no '| $launcher' line"
merge_line=$(grep '^marsupial campaign merge ' <<<"$block") ||
  fail "docs/campaigns.md: the recipe has no merge line"
work=$binary_dir/test_scratch/campaign_${launcher}_test
make_recipe_folder "$work"
cd "$work"
printf '%s\n' "$count_line" "$launcher_line" "$merge_line" >recipe.sh
echo "--- $work/recipe.sh"
cat recipe.sh
bash -euo pipefail recipe.sh || fail "the recipe failed"
check_against_reference "$work/OUT"

if [ "$launcher" = parallel ]; then
  # One job log line per task, each exit value 0 (column 7).
  jobs=$(awk 'NR > 1 && $7 == 0' OUT.joblog | wc -l)
  (($(task_count) == jobs)) || fail "OUT.joblog: $jobs successful jobs: $(cat OUT.joblog)"
  # The same line again runs no task: every result.json keeps its inode and mtime.
  before=$(find OUT/tasks -name result.json -exec stat -c '%n %i %Y.%y' {} + | sort)
  printf '%s\n' "$count_line" "$launcher_line" >again.sh
  bash -euo pipefail again.sh || fail "the recipe's second run failed"
  after=$(find OUT/tasks -name result.json -exec stat -c '%n %i %Y.%y' {} + | sort)
  [ "$before" = "$after" ] || fail "the second run rewrote results: $before -> $after"
fi
echo "$launcher: $(task_count) tasks merged equal to the -j 1 run's"
