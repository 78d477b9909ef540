#!/usr/bin/env bash
# Configure and build teleomap (Release) into build/. Assumes scripts/install-deps.sh has run.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache keys on paths relative to the checkout's parent, so every checkout (a CI clone, a git
# worktree) reuses the objects of the others. The absolute data paths live in two sources only.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(cd .. && pwd)}"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build build --parallel "$(nproc)"
