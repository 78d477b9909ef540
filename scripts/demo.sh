#!/usr/bin/env bash
# Install the dependencies, build, and run the main job on built-in defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
./build/apps/teleomap demo "$@"
