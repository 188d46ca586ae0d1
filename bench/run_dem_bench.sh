#!/usr/bin/env bash
# The DEM benchmark of docs/benchmarks.md: granet's engine and LAMMPS (Debian package `lammps`,
# pair_style granular hertz/material + tangential mindlin) on the same dense 4000-grain packing
# in equilibrium (static contacts), same material, time step and skin, one core, the same number
# of steps, three runs each, in one go. Prints a markdown table of medians. Not a test.
#   bench/run_dem_bench.sh [steps]
# GRANET_DEM_BASELINE=/path/to/dem_bench adds a third code to every repetition: a dem_bench built
# from another commit (with LD_LIBRARY_PATH pointing at its libraries), so that a change to the
# engine is measured before and after in the same run.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
steps=${1:-10000}
"$root/tools/setup.sh" > /dev/null
command -v lmp > /dev/null || apt-get install -y lammps > /dev/null
work=$build/bench/dem
mkdir -p "$work"
"$build/bench/dem_bench" prepare "$root/data/examples/perturbed_fcc_500.txt" "$work/dense4000.h5" "$work/dense4000.lmp"
export OMP_NUM_THREADS=1

peak_kb() { awk '/Maximum resident set size/ {print $6}' "$1"; }

baseline=${GRANET_DEM_BASELINE:-}
rate_of() { echo "$1" | sed -E 's/.*"particle_steps_per_second":([0-9.e+-]+).*/\1/'; }
granet_rates=() granet_memory=() lammps_rates=() lammps_memory=() baseline_rates=() baseline_memory=()
for repetition in 1 2 3; do
  if [ -n "$baseline" ]; then
    line=$(/usr/bin/time -v -o "$work/baseline.time" "$baseline" run "$work/dense4000.h5" "$steps")
    baseline_rates+=("$(rate_of "$line")")
    baseline_memory+=("$(peak_kb "$work/baseline.time")")
  fi
  line=$(/usr/bin/time -v -o "$work/granet.time" "$build/bench/dem_bench" run "$work/dense4000.h5" "$steps")
  granet_rates+=("$(rate_of "$line")")
  granet_memory+=("$(peak_kb "$work/granet.time")")
  dt=$(echo "$line" | sed -E 's/.*"time_step":([0-9.e+-]+).*/\1/')
  skin=$(echo "$line" | sed -E 's/.*"skin":([0-9.e+-]+).*/\1/')
  contacts=$(echo "$line" | sed -E 's/.*"contacts":([0-9]+).*/\1/')
  cat > "$work/bench.in" <<LMP
units si
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
newton on
read_data $work/dense4000.lmp
pair_style granular
pair_coeff * * hertz/material 7e10 0.5 0.3 tangential mindlin NULL 1.0 0.3 damping tsuji
neighbor $skin bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere
timestep $dt
thermo $steps
run $steps
LMP
  /usr/bin/time -v -o "$work/lammps.time" lmp -in "$work/bench.in" -log none > "$work/lammps.out"
  loop=$(awk '/^Loop time of/ {print $4}' "$work/lammps.out")
  lammps_rates+=("$(awk -v s="$steps" -v t="$loop" 'BEGIN {printf "%.6g", s * 4000 / t}')")
  lammps_memory+=("$(peak_kb "$work/lammps.time")")
done

median() { printf '%s\n' "$@" | sort -g | sed -n 2p; }
g=$(median "${granet_rates[@]}") l=$(median "${lammps_rates[@]}")
gm=$(median "${granet_memory[@]}") lm=$(median "${lammps_memory[@]}")
echo "4000 grains, $contacts contacts, $steps steps, time step $dt s, skin $skin m, one core"
echo
echo "| code | particle-steps/s (median of 3) | runs | peak memory MB | ratio to LAMMPS |"
echo "|---|---|---|---|---|"
awk -v g="$g" -v l="$l" -v gm="$gm" -v lm="$lm" -v gr="${granet_rates[*]}" -v lr="${lammps_rates[*]}" 'BEGIN {
  printf "| granet | %.3g | %s | %.0f | %.2f |\n", g, gr, gm / 1024, g / l
  printf "| LAMMPS (pair granular, newton on) | %.3g | %s | %.0f | 1.00 |\n", l, lr, lm / 1024
}'
if [ -n "$baseline" ]; then
  b=$(median "${baseline_rates[@]}") bm=$(median "${baseline_memory[@]}")
  awk -v b="$b" -v g="$g" -v l="$l" -v bm="$bm" -v br="${baseline_rates[*]}" -v path="$baseline" 'BEGIN {
    printf "| baseline (%s) | %.3g | %s | %.0f | %.2f |\n", path, b, br, bm / 1024, b / l
    printf "\ngranet / baseline: %.3f\n", g / b
  }'
fi
