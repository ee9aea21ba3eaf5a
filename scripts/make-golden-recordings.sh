#!/usr/bin/env bash
# Regenerates the golden recordings of the replay tests — never by hand. For each golden, minderd
# runs with tests/data/replay/golden-config.json (follow_nearest, so the control loop drives),
# records N frames into tests/data/replay/NAME, and `minder-eval replay` of the result is stored
# as the expected output (expected.jsonl).
#
#   scripts/make-golden-recordings.sh                 # both goldens below
#   scripts/make-golden-recordings.sh --source SPEC --name NAME [--frames N] [--format png|jpeg]
#
# The goldens:
#   sim-follow     the simulated robot (`--source sim`: the `follow` scenario, camera rendered from
#                  the room, devices driven by it), 60 frames (3 s at 20 fps), PNG: lossless, and
#                  the rendered frames compress well (≈ 12 KB each)
#   synthetic-sim  the synthetic scene (two drawn faces, 320x240, 15 fps) with every device on its
#                  byte-exact simulator behind a pty, so the serial links are recorded too; 40
#                  frames, JPEG q95
# Needs a build in $BUILD_DIR (default build/) with minderd and minder-eval.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}

# make_golden NAME SOURCE FRAMES FORMAT
make_golden() {
  local out=tests/data/replay/$1 data
  data=$(mktemp -d)
  rm -rf "$out"
  # A fresh data directory: no enrolled people but those the simulated robot enrols itself.
  "$build/bin/minderd" --config tests/data/replay/golden-config.json --source "$2" \
    --listen 127.0.0.1:0 --data-dir "$data" --log-level warn \
    --record "$out" --record-format "$4" --record-frames "$3"
  rm -rf "$data"
  "$build/bin/minder-eval" replay "$out" > "$out/expected.jsonl"
  echo "golden: $out ($(wc -l < "$out/expected.jsonl") expected messages, $(du -sh "$out" | cut -f1))" >&2
}

if (($# == 0)); then
  make_golden sim-follow sim 60 png
  make_golden synthetic-sim 'synthetic?width=320&height=240&seed=3&fps=15' 40 jpeg
  exit 0
fi
usage() { echo "usage: $0 [--source SPEC --name NAME [--frames N] [--format png|jpeg]]" >&2; exit 2; }
name='' source_spec='' frames=60 format=png
while (($#)); do
  case $1 in
    --source) source_spec=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    --format) format=$2; shift 2 ;;
    *) usage ;;
  esac
done
[[ -n $name && -n $source_spec ]] || usage
make_golden "$name" "$source_spec" "$frames" "$format"
