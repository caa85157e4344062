#!/usr/bin/python3
"""Compares two campaign results.csv files as tests/campaign/campaign_run_test.cpp does: every
column but the wall-clock ones equal, the reasons with the durations they quote masked, and no
task missing. Prints each difference; exit 0 when equal, 1 when not.

usage: same_results.py EXPECTED.csv ACTUAL.csv TASK_COUNT
"""
import csv
import re
import sys

WALL_CLOCK_COLUMNS = {"task_time", "planning_time", "optimization_time", "first_solution_time",
                      "sim_wall_time"}
# "no path found in 0.25 s": a number of seconds, not the start of a longer word.
DURATION = re.compile(r"[0-9.]+ s(?![A-Za-z0-9])")


def read(path):
    with open(path, newline="", encoding="utf-8") as file:
        return list(csv.DictReader(file))


def main():
    expected_path, actual_path, task_count = sys.argv[1], sys.argv[2], int(sys.argv[3])
    expected, actual = read(expected_path), read(actual_path)
    differences = []
    for name, table in (("expected", expected), ("actual", actual)):
        if len(table) != task_count:
            differences.append(f"{name}: {len(table)} rows, {task_count} tasks")
        differences += [f"{name}: task {row['index']} is missing" for row in table
                        if row["status"] == "missing"]
    for want, got in zip(expected, actual):
        if set(want) != set(got):
            differences.append(f"task {want['index']}: columns {sorted(set(want) ^ set(got))}")
        for column in sorted(set(want) & set(got) - WALL_CLOCK_COLUMNS):
            a, b = want[column], got[column]
            if column == "reason":
                a, b = DURATION.sub("# s", a), DURATION.sub("# s", b)
            if a != b:
                differences.append(f"task {want['index']}, {column}: {a!r} != {b!r}")
    for line in differences:
        print(f"{actual_path}: {line}")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
