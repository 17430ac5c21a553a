#!/usr/bin/env bash
# Runs every benchmark executable (devel/lib/<pkg>/bench_*). Each writes
# build/bench/<name>.json ($GO2_BENCH_DIR) with its numbers, its baseline run in
# the same process, and its targets; then one table of all of them is printed.
set -euo pipefail
BUILD=${1:?build dir}
DEVEL=${2:?devel dir}
export PATH=/usr/bin:/bin:$PATH
set +u; source "$DEVEL/setup.bash"; set -u
export GO2_BENCH_DIR="$BUILD/bench"
mkdir -p "$GO2_BENCH_DIR"
mapfile -t benches < <(find "$DEVEL/lib" -maxdepth 2 -type f -name 'bench_*' -perm -u+x | sort)
if [ ${#benches[@]} -eq 0 ]; then
  echo "bench: no benchmark executables built yet (devel/lib/*/bench_*)"
  exit 1
fi
status=0
for b in "${benches[@]}"; do
  echo "== $(basename "$(dirname "$b")")/$(basename "$b")"
  if ! "$b"; then echo "bench: $b failed"; status=1; fi
done
/usr/bin/python3 "$(dirname "$0")/bench_table.py" "$GO2_BENCH_DIR"
exit $status
