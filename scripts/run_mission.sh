#!/usr/bin/env bash
# `make run`: the S2 mission headless with method:=sa, then its summary.
# Until the bring-up exists it stops with one line naming what is missing.
set -euo pipefail
DEVEL=${1:?devel dir}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
export PATH=/usr/bin:/bin:$PATH
set +u; source "$DEVEL/setup.bash"; set -u
need=(
  "go2_rescue/launch/s2.launch"
  "go2_rescue/scripts/mission_summary.py"
  "go2_rescue/scenarios/s2.yaml"
)
for f in "${need[@]}"; do
  if [ ! -e "$ROOT/$f" ]; then
    echo "make run: the mission bring-up is not built yet: missing $f" >&2
    exit 2
  fi
done
exec roslaunch go2_rescue s2.launch method:=sa headless:=true
