#!/usr/bin/env bash
# The test suite under the sanitizers (docs/testing.md#sanitizers), each in its own build tree:
#   asan  the module tests (labels core, hardware, api, server, mqtt) under AddressSanitizer,
#         LeakSanitizer and UndefinedBehaviorSanitizer, in build-asan/ (CMake preset asan);
#   tsan  the concurrency tests (label concurrency) under ThreadSanitizer, in build-tsan/
#         (preset tsan), which builds only those tests and the executables they start.
# A sanitizer report fails the test that produced it, and so this script. scripts/test.sh runs it
# after the normal suite; alone: `bash scripts/sanitizers.sh [asan|tsan]` (no argument: both).
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
case "$which" in all | asan | tsan) ;; *) echo "usage: $0 [asan|tsan]" >&2; exit 2 ;; esac
jobs=$(nproc)

# halt_on_error stops a test at its first report, so a failing test's output ends with it; the
# -g1 line tables of the presets put file:line into each stack frame.
export ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:detect_stack_use_after_return=1:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export TSAN_OPTIONS=second_deadlock_stack=1:halt_on_error=1

if [[ $which == all || $which == asan ]]; then
  cmake --preset asan
  cmake --build build-asan -j"$jobs"
  ctest --test-dir build-asan -L '^(core|hardware|api|server|mqtt)$' --output-on-failure -j"$jobs" --timeout 900
fi
if [[ $which == all || $which == tsan ]]; then
  cmake --preset tsan
  cmake --build build-tsan -j"$jobs" --target minder_concurrency_tests
  ctest --test-dir build-tsan -L '^concurrency$' --output-on-failure -j"$jobs" --timeout 900
fi
