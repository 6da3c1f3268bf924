#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Runs two collmap binaries on every scenario of a folder and compares what they write, byte for
# byte: for a change that must not alter behaviour (a move of files, a split of targets).
#   tests/tools/compare_outputs.sh OLD_COLLMAP NEW_COLLMAP [SCENARIO_DIR] [WORK_DIR]
# Per scenario: `analyze` (its summary and report.json), `plot` of the paths and the map of every
# pair, `view`, `areas` (its report.json) and `plot --figure areas` of every pair; once: `demo`,
# `study velocity` with its plot. Both binaries run in folders of the same name, so the paths they
# print agree. Exits 1 and lists the files that differ, 0 when all are identical.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_COLLMAP NEW_COLLMAP [SCENARIO_DIR] [WORK_DIR]" >&2
  exit 2
fi
old=$(realpath "$1")
new=$(realpath "$2")
here=$(cd "$(dirname "$0")/../.." && pwd)
scenarios=$(realpath "${3:-$here/data/scenarios}")
work=${4:-$(mktemp -d /tmp/collmap-compare.XXXXXX)}
mkdir -p "$work"
work=$(realpath "$work")

# Pair names "HIGH,LOW" of a report, one a line.
pairs() {
  sed -n 's/^   "high": "\(.*\)",$/\1/p; s/^   "low": "\(.*\)",$/\1/p' "$1" | paste -d, - -
}

# run BIN SIDE: every output of BIN under $work/SIDE/run (SIDE is moved there afterwards so that
# both binaries see the same folder names).
run() {
  local bin=$1 side=$2 dir=$work/run
  rm -rf "$dir"
  mkdir -p "$dir"
  (
    cd "$dir"
    for scenario in "$scenarios"/*.yaml; do
      local name
      name=$(basename "$scenario" .yaml)
      mkdir -p "$name"
      (
        cd "$name"
        "$bin" analyze "$scenario" --out analyze > analyze.txt 2>&1 || echo "exit $?" >> analyze.txt
        if [ -f analyze/report.json ]; then
          "$bin" view analyze/report.json -o view.html > view.txt 2>&1 || echo "exit $?" >> view.txt
          local i=0
          for pair in $(pairs analyze/report.json); do
            i=$((i + 1))
            for figure in paths map; do
              "$bin" plot analyze/report.json --figure "$figure" --pair "$pair" \
                -o "$figure-$i.svg" >> plot.txt 2>&1 || echo "exit $?" >> plot.txt
            done
          done
        fi
        "$bin" areas "$scenario" --out areas > areas.txt 2>&1 || echo "exit $?" >> areas.txt
        if [ -f areas/report.json ]; then
          local i=0
          for pair in $(pairs areas/report.json); do
            i=$((i + 1))
            "$bin" plot areas/report.json --figure areas --pair "$pair" -o "areas-$i.svg" \
              >> plot.txt 2>&1 || echo "exit $?" >> plot.txt
          done
        fi
      )
    done
    "$bin" demo --out demo > demo.txt 2>&1 || echo "exit $?" >> demo.txt
    "$bin" study velocity "$scenarios/paper_table1.yaml" --out study > study.txt 2>&1 ||
      echo "exit $?" >> study.txt
    if [ -f study/study.json ]; then
      "$bin" plot study/study.json --figure study -o study.svg >> study.txt 2>&1 ||
        echo "exit $?" >> study.txt
    fi
  )
  rm -rf "${work:?}/$side"
  mv "$dir" "$work/$side"
}

echo "compare_outputs: $old against $new on $scenarios (in $work)" >&2
run "$old" old
run "$new" new
count=$(find "$work/old" -type f | wc -l)
if diff -r -q "$work/old" "$work/new"; then
  echo "compare_outputs: all $count files identical" >&2
else
  echo "compare_outputs: the files above differ (of $count)" >&2
  exit 1
fi
