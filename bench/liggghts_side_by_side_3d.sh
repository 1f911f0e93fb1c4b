#!/usr/bin/env bash
# millsim against LIGGGHTS 3.8 on the standard mill as a periodic 3D slab, in one run: the
# same settled spheres (sizes, masses, positions, velocities, spins), Hooke contacts with the
# same stiffness, damping and friction, the liner's cross-section extruded over the slab's
# period as an STL turning at the same speed, periodic along the axis, the same time step and
# number of steps, the mill turning. The issue's target: millsim at least 6x faster per step.
# Usage: bench/liggghts_side_by_side_3d.sh [STEPS [ARC_PIECES [SCENE|- [TURNED]]]]
#   defaults 20000 steps, 30 chords per arc, the standard slab (-), TURNED 0: the steps start
#   from the bed settled at rest; TURNED > 0: after the mill has turned that many revolutions
#   (the charge cascading, as in a run's measured revolutions).
# Installs the Debian package `liggghts` when it is missing (needs root). Single thread.
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-20000}
pieces=${2:-30}
generator=build/bin/millsim_liggghts_input_3d
[ -x "$generator" ] || { echo "build the millsim_liggghts_input_3d target first" >&2; exit 2; }
if ! command -v liggghts >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y liggghts >/dev/null
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
"$generator" "$dir" "$steps" "$pieces" "${3:--}" "${4:-0}" | tee "$dir/millsim.txt"
field() { awk -v k="$1" '$1 == k {print $2}' "$2"; }

# LIGGGHTS's "Loop time of T on 1 procs for N steps" is the time of the run alone.
(cd "$dir" && OMP_NUM_THREADS=1 liggghts -echo none -in in.mill >liggghts.log 2>&1) ||
  { cat "$dir/liggghts.log" >&2; exit 1; }
loop=$(awk '/^Loop time of/ {print $4}' "$dir/liggghts.log" | tail -1)
l_turning=$(echo "scale=4; 1000000 * $loop / $steps" | bc)
l_mass=$(awk '/^total_mass/ {print $2}' "$dir/liggghts.log" | head -1)
m_turning=$(field millsim_us_per_step_turning "$dir/millsim.txt")
balls=$(field balls "$dir/millsim.txt")
echo "liggghts_total_mass $l_mass (millsim: $(field expected_total_mass "$dir/millsim.txt"))"
printf '%-10s %14s %14s %8s\n' "slab" "millsim us/step" "LIGGGHTS us/step" "ratio"
printf '%-10s %14.2f %14.2f %8.1f\n' turning "$m_turning" "$l_turning" \
  "$(echo "$l_turning / $m_turning" | bc -l)"
echo "millsim: $(echo "scale=1; $balls / $m_turning" | bc) M particle-steps/s;" \
  "LIGGGHTS: $(echo "scale=1; $balls / $l_turning" | bc) M particle-steps/s"
