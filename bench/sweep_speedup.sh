#!/usr/bin/env bash
# Wall time of the benchmark study with 1 and 2 threads, and the speed-up. Usage:
#   bench/sweep_speedup.sh [build/bin/millsim]
# Prints the load average before each run: the machine should be otherwise idle.
set -euo pipefail
cd "$(dirname "$0")/.."
millsim=${1:-build/bin/millsim}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
seconds() { # runs a sweep into a fresh directory, prints its wall time [s]
  local start end
  start=$(date +%s.%N)
  "$millsim" sweep bench/sweep_study.toml -j "$1" -o "$out/j$1" >/dev/null 2>&1
  end=$(date +%s.%N)
  echo "$end - $start" | bc
}
echo "load average before 1 thread: $(cut -d' ' -f1-3 /proc/loadavg)"
t1=$(seconds 1)
echo "load average before 2 threads: $(cut -d' ' -f1-3 /proc/loadavg)"
t2=$(seconds 2)
cmp <(sed 's/,[^,]*$//' "$out/j1/results.csv") <(sed 's/,[^,]*$//' "$out/j2/results.csv")
echo "1 thread: ${t1} s, 2 threads: ${t2} s, speed-up $(echo "scale=2; $t1 / $t2" | bc) (results identical)"
