#!/usr/bin/env bash
# Issue 12's thread scaling: `minder-eval pipeline` on eight faces at 640x480 with 1 and with 2
# threads, back to back, for the fast profile and the default config, ROUNDS times each (the
# order alternates, so a change in the machine's load hits both). Prints one line per run (fps on
# the wall clock, CPU ms per frame over both threads, the load average before the run) and the
# median fps ratio per config. Needs two idle cores to mean anything.
#
#   bench/threads.sh [ROUNDS=3] [FRAMES_DIR=/tmp/eight-perf]
# The frames are written once (tracking-synth, type C, 8 faces, 150 frames, seed 1, 480x360,
# replayed at --scale 1.33334) if FRAMES_DIR has none. Run from the repository root after
# `cmake --build build --target minder-eval`.
set -euo pipefail

rounds=${1:-3}
frames=${2:-/tmp/eight-perf}
eval_bin=build/bin/minder-eval
shared=../shared/data/detection/dlib_faces

[[ -x $eval_bin ]] || { echo "build $eval_bin first" >&2; exit 1; }
if [[ ! -f $frames/00149.png ]]; then
  "$eval_bin" tracking-synth --photos "$shared" --gt "$shared/gt_boxes.csv" --type C --faces 8 --frames 150 \
    --seed 1 --write-frames "$frames" >/dev/null
fi

run() {  # config threads -> "fps cpu_ms_per_frame"
  local config=$1 threads=$2 args=()
  [[ $config == fast ]] && args=(--config bench/fast_profile.json)
  "$eval_bin" pipeline --frames "$frames/%05d.png" --first 0 --last 149 --scale 1.33334 --threads "$threads" \
    --clock wall --no-baseline "${args[@]}" 2>/dev/null |
    python3 -c 'import json,sys; r=json.load(sys.stdin); print("%.1f %.2f" % (r["fps"], r["cpu_ms_per_frame"]))'
}

load() { cut -d' ' -f1 /proc/loadavg; }

for config in fast default; do
  ratios=()
  for ((i = 0; i < rounds; i++)); do
    order=(1 2)
    ((i % 2)) && order=(2 1)
    declare -A fps=()
    for t in "${order[@]}"; do
      before=$(load)
      read -r f cpu < <(run "$config" "$t")
      fps[$t]=$f
      printf '%-7s threads=%d fps=%7.1f cpu_ms_per_frame=%6.2f load=%s\n' "$config" "$t" "$f" "$cpu" "$before"
    done
    ratios+=("$(python3 -c "print('%.2f' % (${fps[2]} / ${fps[1]}))")")
    unset fps
  done
  printf '%-7s 2-thread / 1-thread fps: %s (median %s)\n' "$config" "${ratios[*]}" \
    "$(printf '%s\n' "${ratios[@]}" | sort -n | sed -n "$(((${#ratios[@]} + 1) / 2))p")"
done
