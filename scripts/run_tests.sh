#!/usr/bin/env bash
# Runs every gtest and rostest registered with catkin, then prints the totals
# over all JUnit results as its last line: "N passed, M failed".
set -uo pipefail
BUILD=${1:?build dir}
DEVEL=${2:?devel dir}
export PATH=/usr/bin:/bin:$PATH
# shellcheck disable=SC1091
set +u; source "$DEVEL/setup.bash"; set -u
rm -rf "$BUILD/test_results"
mkdir -p "$BUILD/test_results"
# One test at a time: rostests start simulators whose lockstep timing should
# not compete for the two cores with a second test.
cmake --build "$BUILD" --target run_tests -- -j1 --no-print-directory -k >"$BUILD/run_tests.log" 2>&1
rc=$?
grep -E "^\[ *(RUN|FAILED|  OK) *\]|^\[ROSTEST\]|^\[ROSUNIT\]|FAILURE|ERROR|Ran [0-9]+ test" "$BUILD/run_tests.log" | grep -vE "^\[ +OK +\]" | tail -200
/usr/bin/python3 "$(dirname "$0")/test_summary.py" "$BUILD/test_results" "$rc"
