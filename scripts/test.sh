#!/usr/bin/env bash
# The test command of the README: installs, builds, and runs every test through ctest; then the
# same suite against a sanitizer build (scripts/sanitize.sh: ASan + UBSan, build-sanitize/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
scripts/sanitize.sh
