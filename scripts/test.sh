#!/usr/bin/env bash
# Installs dependencies, builds and runs the test suite (every label but the full catalog).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup_debian.sh
bash scripts/build.sh
# The full-catalog squeeze-and-lift (label "catalog", 25-40 min here) is left to
# `ctest -L catalog`; everything else runs. Extra arguments go to ctest.
cd build && ctest --output-on-failure -j"$(nproc)" -LE "^catalog$" "$@"
