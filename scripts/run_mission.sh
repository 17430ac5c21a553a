#!/usr/bin/env bash
# `make run`: the S2 mission of the ROS graph, headless, method sa, lockstep at full speed,
# with a one-line progress display and the mission summary at the end. Its exit code says
# whether the mission COMPLETED (0). Extra arguments go to go2_rescue/scripts/run_mission.
set -euo pipefail
DEVEL=${1:?devel dir}
shift
export PATH=/usr/bin:/bin:$PATH
set +u; source "$DEVEL/setup.bash"; set -u
exec rosrun go2_rescue run_mission --scenario s2 --method sa --seed 1 "$@"
