#!/usr/bin/env bash
# rviz_snapshot.sh [OUT.png] [SIM_S] [launch args...]: runs the S2 mission (sa) with rviz under
# Xvfb, in lockstep at real time, and saves a screenshot of the whole screen once the mission
# has SIM_S seconds of sim time behind it (default 120 s), then ends the mission.
# Needs xvfb, x11-apps (xwd) and imagemagick (scripts/install_deps.sh).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT=${1:-$ROOT/docs/img/rviz_mission.png}
SIM_S=${2:-120}
shift $(( $# > 2 ? 2 : $# )) || true
export PATH=/usr/bin:/bin:$PATH
set +u; source "$ROOT/devel/setup.bash"; set -u
DISPLAY_NUM=:$((90 + RANDOM % 9))
PORT=$((20000 + RANDOM % 20000))
WORK=$(mktemp -d)
Xvfb "$DISPLAY_NUM" -screen 0 1600x1000x24 >"$WORK/xvfb.log" 2>&1 &
XVFB=$!
export DISPLAY=$DISPLAY_NUM ROS_MASTER_URI=http://127.0.0.1:$PORT ROS_HOME=$WORK/ros_home
cleanup() { kill "$LAUNCH" 2>/dev/null || true; sleep 2; kill "$XVFB" 2>/dev/null || true; }
roslaunch -p "$PORT" go2_rescue s2.launch method:=sa headless:=false rtf:=2 output_dir:="$WORK" "$@" \
  >"$WORK/launch.log" 2>&1 &
LAUNCH=$!
trap cleanup EXIT
deadline=$((SECONDS + 900))
while [ $SECONDS -lt $deadline ]; do
  t=$(timeout 10 rostopic echo -n 1 mission/status/elapsed_s 2>/dev/null | head -1 || true)
  if [ -n "$t" ] && awk "BEGIN{exit !($t >= $SIM_S)}"; then break; fi
  sleep 2
done
mkdir -p "$(dirname "$OUT")"
xwd -root -display "$DISPLAY_NUM" | convert xwd:- "$OUT"
echo "rviz_snapshot: $OUT at sim time ${t:-?} s"
