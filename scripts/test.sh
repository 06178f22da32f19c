#!/usr/bin/env bash
# The whole test suite: set up (packages + build), then every CTest test.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$here/scripts/setup.sh"
ctest --test-dir "$here/build" --output-on-failure -j2 --timeout 600
