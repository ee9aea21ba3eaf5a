#!/usr/bin/env bash
# How exactly replays reproduce live sessions of the simulated robot: for each scenario and seed,
# minderd records FRAMES frames of `--source sim` (the default config: the robot follows the
# master it recognises) and `minder-eval replay --expect` compares the replay with what the live
# run broadcast (messages.jsonl). Prints one Markdown table row per session.
#
#   scripts/replay-match.sh [--frames N] [--format png|jpeg] [--seeds "1 2"] [--scenarios "follow crowd"]
#
# Needs minderd and minder-eval in $BUILD_DIR (default build/).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
frames=300 format=png seeds="1 2" scenarios="follow crowd household attention"
while (($#)); do
  case $1 in
    --frames) frames=$2; shift 2 ;;
    --format) format=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --scenarios) scenarios=$2; shift 2 ;;
    *) echo "usage: $0 [--frames N] [--format png|jpeg] [--seeds LIST] [--scenarios LIST]" >&2; exit 2 ;;
  esac
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| scenario | seed | format | frames | frames matched | mismatches | control messages | identity changes live / replay | byte-identical |"
echo "|---|---|---|---|---|---|---|---|---|"
for scenario in $scenarios; do
  for seed in $seeds; do
    run=$work/$scenario-$seed
    mkdir -p "$run/data"
    echo "{\"sim\": {\"scenario\": \"$scenario\", \"seed\": $seed}}" > "$run/config.json"
    "$build/bin/minderd" --config "$run/config.json" --source sim --listen 127.0.0.1:0 --data-dir "$run/data" \
      --log-level warn --record "$run/rec" --record-format "$format" --record-frames "$frames"
    status=0
    "$build/bin/minder-eval" replay "$run/rec" --expect "$run/rec/messages.jsonl" > "$run/report.json" 2>/dev/null || status=$?
    ((status == 0 || status == 3)) || { echo "minder-eval replay exited $status" >&2; exit 1; }
    "$build/bin/minder-eval" replay "$run/rec" > "$run/replayed.jsonl" 2>/dev/null
    same=no
    cmp -s "$run/replayed.jsonl" "$run/rec/messages.jsonl" && same=yes
    controls=$(grep -c '"type":"control"' "$run/rec/messages.jsonl" || true)
    python3 - "$run/report.json" "$scenario" "$seed" "$format" "$controls" "$same" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
_, _, scenario, seed, fmt, controls, same = sys.argv
print(f"| {scenario} | {seed} | {fmt} | {r['frames']} | {r['matched']} | {r['mismatch_count']} | {controls} | "
      f"{r['identity_changes_expected']} / {r['identity_changes_got']} | {same} |")
PY
    rm -rf "$run"
  done
done
