#!/usr/bin/env bash
# Installs the Debian 12 packages go2_rescue needs. Idempotent: only missing
# packages are installed; apt-get update runs only when something is missing.
# Uses sudo only when not root. apt only (no pip, no downloads).
set -euo pipefail

PKGS=(
  build-essential cmake ccache clang-format pkg-config
  ros-base-dev libroscpp-dev libnodelet-dev pluginlib-dev libtf2-ros-dev
  libtf2-geometry-msgs-dev libtf2-eigen-dev libtf2-sensor-msgs-dev
  ros-message-generation ros-message-runtime
  libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libnav-msgs-dev
  libvisualization-msgs-dev libros-rosgraph-msgs-dev libstd-srvs-dev
  rviz librviz-dev python3-rostest rosbash python3-roslaunch catkin python3-rosnode python3-rostopic
  liboctomap-dev libbullet-dev libbullet-extras-dev libpcl-dev libpcl-conversions-dev
  libopencv-dev libcv-bridge-dev libeigen3-dev liburdf-dev liburdfdom-dev
  ros-robot-state-publisher libembree-dev libyaml-cpp-dev libgtest-dev googletest
  python3-geometry-msgs python3-sensor-msgs python3-nav-msgs python3-visualization-msgs
  python3-rosgraph-msgs python3-std-srvs python3-tf2-ros python3-rosbag python3-rosservice
  python3-rosparam python3-cv-bridge librosbag-dev libdiagnostic-msgs-dev python3-diagnostic-msgs
  nlohmann-json3-dev
  xvfb x11-apps imagemagick python3-numpy python3-scipy python3-matplotlib python3-yaml
  # evaluator (go2_rescue/scripts/evaluate): tables, progress bar, tests, cluster backends
  python3-pandas python3-tqdm python3-nose parallel slurmctld slurmd slurm-client munge
)

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PKGS[@]} Debian packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install_deps: installing ${#missing[@]} missing packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install_deps: done"
