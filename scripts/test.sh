#!/usr/bin/env bash
# Quick start, command 2: install dependencies, build, and run the whole test suite (GoogleTest
# through ctest, then the browser tests of the dashboard when they are present).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# --- fuzz smoke run (docs/fuzzing.md) ------------------------------------------------------------
# The libFuzzer targets are built with clang in build-fuzz/, so that ctest's label fuzz runs each
# one briefly on its seed corpus; without clang's libFuzzer runtime those tests skip.
# MINDER_FUZZ_SMOKE=0 leaves the fuzz build out.
if [[ "${MINDER_FUZZ_SMOKE:-1}" == "1" ]]; then
  if bash scripts/fuzz.sh --available; then
    bash scripts/fuzz.sh --build
  else
    echo "test: clang cannot link libFuzzer targets here (scripts/setup.sh installs it); the fuzz tests skip" >&2
  fi
fi
# --- end of the fuzz smoke run -------------------------------------------------------------------
ctest --test-dir build --output-on-failure -j2 --timeout 600

# --- Sanitizers: tests under ASan+UBSan and TSan (docs/testing.md#sanitizers) -----------------
# Own build trees (build-asan/, build-tsan/); alone: bash scripts/sanitizers.sh [asan|tsan].
bash scripts/sanitizers.sh
# -----------------------------------------------------------------------------------------------
