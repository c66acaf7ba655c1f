#!/usr/bin/env bash
# Sets everything up, then plans a route through the bundled example floor plan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
.venv/bin/orthowatch solve examples/floorplan.json
.venv/bin/orthowatch solve examples/floorplan.json --visibility axis
