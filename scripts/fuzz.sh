#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, docs/fuzzing.md) with Debian's clang in build-fuzz/ and
# runs them.
#
#   scripts/fuzz.sh [TARGET|all] [SECONDS]   build, then fuzz TARGET (default: all, one after
#                                            another) for SECONDS each (default 60)
#   scripts/fuzz.sh --build                  build every target, run none
#   scripts/fuzz.sh --run TARGET SECONDS     fuzz an already built target (no build step)
#   scripts/fuzz.sh --list                   the target names
#   scripts/fuzz.sh --smoke TARGET SECONDS   run an already built target on its seed corpus only,
#                                            with a fixed libFuzzer seed so that a test run is
#                                            reproducible (ctest label fuzz); exits 77 when it is
#                                            not built
#   scripts/fuzz.sh --available              exit 0 when clang can build libFuzzer targets here
#
# A run grows build-fuzz/corpus/TARGET (seeded from fuzz/corpus/TARGET, which it never writes)
# and appends "target seconds executions coverage features corpus clean|FAILED" to
# build-fuzz/fuzz-summary.tsv.
# A crash, leak, UB report, timeout or broken invariant leaves its input in
# build-fuzz/artifacts/TARGET/ and makes the script exit non-zero; reproduce it with
# `build-fuzz/bin/fuzz_TARGET FILE`.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MINDER_FUZZ_BUILD_DIR:-build-fuzz}
# Extra libFuzzer options for every run (the smoke run fixes the seed).
extra_opts=()

targets() { for f in fuzz/*.cpp; do basename "$f" .cpp; done; }

build_targets() {
  command -v clang++ >/dev/null || { echo "fuzz: clang++ not found (scripts/setup.sh installs clang)" >&2; exit 2; }
  local launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # -O1 keeps the build quick and the stack traces exact; asserts stay on (no NDEBUG).
  CC=clang CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 \
    -DMINDER_FUZZ=ON -DMINDER_BUILD_TESTS=OFF -DBUILD_TESTING=OFF -DMINDER_WARNINGS_AS_ERRORS=OFF \
    "${launcher[@]}" >/dev/null
  cmake --build "$build" -j"$(nproc)" --target "$@"
}

# Inputs beyond libFuzzer's default 4 kB only where the format has a reason for them.
max_len() {
  case $1 in
    config|recording|http_request|multipart) echo 65536 ;;
    *) echo 4096 ;;
  esac
}

# Whether clang and its libFuzzer + sanitizer runtimes (libclang-rt-14-dev) link a target.
available() {
  command -v clang++ >/dev/null || return 1
  local dir rc=0
  dir=$(mktemp -d)
  printf '%s\n' '#include <cstddef>' '#include <cstdint>' \
    'extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }' >"$dir/probe.cpp"
  clang++ -fsanitize=fuzzer,address,undefined "$dir/probe.cpp" -o "$dir/probe" 2>/dev/null || rc=1
  rm -rf "$dir"
  return "$rc"
}

# run TARGET SECONDS SUMMARY_FILE OUTPUT_CORPUS [READ-ONLY CORPUS…]
run() {
  local target=$1 seconds=$2 summary=$3 out=$4
  shift 4
  local bin=$build/bin/fuzz_$target artifacts=$build/artifacts/$target log
  mkdir -p "$out" "$artifacts"
  log=$(mktemp)
  # A finding exits 1, never libFuzzer's default 77 (ctest's code for a skipped test).
  local opts=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$target")"
              -error_exitcode=1 -timeout_exitcode=1
              -print_final_stats=1 -artifact_prefix="$artifacts/")
  [[ -f fuzz/dict/$target.dict ]] && opts+=(-dict="fuzz/dict/$target.dict")
  opts+=("${extra_opts[@]}")
  local rc=0 result=clean
  TMPDIR=${TMPDIR:-/tmp} "$bin" "${opts[@]}" "$out" "$@" >"$log" 2>&1 || rc=$?
  ((rc == 0)) || result=FAILED
  local execs cov ft corp
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  corp=$(grep -o 'corp: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$target" "$seconds" "${execs:-?}" "${cov:-?}" "${ft:-?}" "${corp:-?}" "$result" |
    tee -a "$summary"
  if ((rc != 0)); then
    echo "fuzz: $target FAILED (exit $rc); its input is in $artifacts/. The report:" >&2
    grep -v '^#[0-9]' "$log" | tail -60 >&2
  fi
  rm -f "$log"
  return "$rc"
}

case ${1:-all} in
  --list) targets; exit 0 ;;
  --available) available; exit $? ;;
  --build) build_targets fuzz_all; exit 0 ;;
  --smoke)
    target=${2:?usage: $0 --smoke TARGET SECONDS}
    seconds=${3:-25}
    if [[ ! -x $build/bin/fuzz_$target ]]; then
      echo "SKIP: $build/bin/fuzz_$target is not built (scripts/fuzz.sh --build, needs clang)"
      exit 77
    fi
    # The test suite must not fail on one machine and pass on the next: the same seed mutates the
    # same inputs in the same order, and a slower machine only stops earlier in that sequence.
    # New findings come from scripts/fuzz.sh runs, which draw a fresh seed each time.
    extra_opts=(-seed=1)
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
    run "$target" "$seconds" /dev/null "$out" "fuzz/corpus/$target"
    exit $? ;;
esac

build_first=1
if [[ ${1:-} == --run ]]; then
  build_first=0
  shift
fi
what=${1:-all}
seconds=${2:-60}
if [[ $what == all ]]; then
  mapfile -t chosen < <(targets)
else
  [[ -f fuzz/$what.cpp ]] || { echo "fuzz: no target '$what' (scripts/fuzz.sh --list)" >&2; exit 2; }
  chosen=("$what")
fi
((build_first)) && build_targets "${chosen[@]/#/fuzz_}"
failed=0
for t in "${chosen[@]}"; do
  mkdir -p "$build/corpus/$t"
  run "$t" "$seconds" "$build/fuzz-summary.tsv" "$build/corpus/$t" "fuzz/corpus/$t" || failed=1
done
exit "$failed"
