#!/usr/bin/env bash
# Regenerates a golden recording for the replay tests from the simulated robot — never by hand:
# minderd runs on a generated scene with every device on its byte-exact simulator behind a pty
# (tests/data/replay/golden-config.json), records N frames, and `minder-eval replay` of the result
# is stored as the expected output (expected.jsonl).
#
#   scripts/make-golden-recordings.sh [--source SPEC] [--frames N] [--name NAME] [--format jpeg|png]
#
# Defaults: the synthetic source (two drawn faces, 320x240, 15 fps), 40 frames, JPEG, name
# synthetic-sim. When the full simulated robot lands (`--source sim`: camera rendered from the
# simulated room, devices driven by it), run with `--source sim --name sim-follow` for a golden of
# the closed loop; nothing else changes. Needs a build in $BUILD_DIR (default build/).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
source_spec='synthetic?width=320&height=240&seed=3&fps=15'
frames=40
name=synthetic-sim
format=jpeg
while (($#)); do
  case $1 in
    --source) source_spec=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --name) name=$2; shift 2 ;;
    --format) format=$2; shift 2 ;;
    *) echo "usage: $0 [--source SPEC] [--frames N] [--name NAME] [--format jpeg|png]" >&2; exit 2 ;;
  esac
done
out=tests/data/replay/$name
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
rm -rf "$out"
# A fresh data directory: no enrolled people, so identities come from the recording alone.
"$build/bin/minderd" --config tests/data/replay/golden-config.json --source "$source_spec" \
  --listen 127.0.0.1:0 --data-dir "$data" --log-level warn \
  --record "$out" --record-format "$format" --record-frames "$frames"
"$build/bin/minder-eval" replay "$out" > "$out/expected.jsonl"
echo "golden: $out ($(wc -l < "$out/expected.jsonl") expected messages, $(du -sh "$out" | cut -f1))" >&2
