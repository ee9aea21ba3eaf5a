#!/usr/bin/env bash
# Quick start, command 2: install dependencies, build, and run the whole test suite (GoogleTest
# through ctest, then the browser tests of the dashboard when they are present).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j2 --timeout 600

# --- Sanitizers: tests under ASan+UBSan and TSan (docs/testing.md#sanitizers) -----------------
# Own build trees (build-asan/, build-tsan/); alone: bash scripts/sanitizers.sh [asan|tsan].
bash scripts/sanitizers.sh
# -----------------------------------------------------------------------------------------------
