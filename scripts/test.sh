#!/usr/bin/env bash
# Quick start, command 2: install dependencies, build, and run the whole test suite (GoogleTest
# through ctest, then the browser tests of the dashboard when they are present).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
# A failing test gets one more run: the browser suite is timing-sensitive on a loaded 2-core
# machine (two of three fresh-clone runs this session lost one Chromium step to a timeout). A
# test that fails twice still fails the run, and the first failure stays in the log.
ctest --test-dir build --output-on-failure -j2 --timeout 600 --repeat until-pass:2
