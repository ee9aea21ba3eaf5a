#!/bin/sh
# The replay tests inside the replay-test image: every golden recording under ROOT (a directory
# holding NAME/manifest.json and NAME/expected.jsonl) must
#   1. replay to its expected output within the documented tolerances (minder-eval replay --expect),
#   2. replay byte-identically twice in a row (determinism in this image's build and libraries).
# Whether the output is also byte-identical to expected.jsonl (made on the developer's machine) is
# reported, not required: the tolerances are the contract across builds.
# Exit status: 0 when every recording passes, 1 otherwise (2 when ROOT holds no recording).
set -eu
root=${1:-/usr/local/share/minder/replay}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
count=0
for manifest in "$root"/*/manifest.json; do
  [ -f "$manifest" ] || continue
  dir=$(dirname "$manifest")
  name=$(basename "$dir")
  count=$((count + 1))
  echo "== $name"
  if ! minder-eval replay "$dir" --expect "$dir/expected.jsonl"; then
    echo "FAIL $name: output differs from expected.jsonl beyond the tolerances"
    status=1
    continue
  fi
  minder-eval replay "$dir" > "$work/first.jsonl"
  minder-eval replay "$dir" > "$work/second.jsonl"
  if ! cmp -s "$work/first.jsonl" "$work/second.jsonl"; then
    echo "FAIL $name: two replays differ"
    status=1
    continue
  fi
  if cmp -s "$work/first.jsonl" "$dir/expected.jsonl"; then
    echo "PASS $name ($(wc -l < "$work/first.jsonl") messages, byte-identical to expected.jsonl)"
  else
    echo "PASS $name ($(wc -l < "$work/first.jsonl") messages, within tolerances, not byte-identical to expected.jsonl)"
  fi
done
[ "$count" -gt 0 ] || { echo "no recordings under $root"; exit 2; }
exit $status
