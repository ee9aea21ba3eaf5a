#!/usr/bin/env bash
# Quick start, command 1: install dependencies, build, and start the embedded default — minderd
# on http://127.0.0.1:8080 with the built-in simulated source. Arguments are passed to minderd.
set -euo pipefail
cd "$(dirname "$0")/.."
MINDER_SETUP_WEB=0 bash scripts/setup.sh
bash scripts/build.sh
exec build/bin/minderd "$@"
