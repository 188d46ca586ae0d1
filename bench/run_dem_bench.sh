#!/usr/bin/env bash
# The DEM benchmark of docs/benchmarks.md: granet's engine and LAMMPS (Debian package `lammps`,
# pair_style granular hertz/material + tangential mindlin) on the same dense packings in
# equilibrium (static contacts), same material, time step and skin, the same number of steps:
# granet on 1 and 2 force-loop threads, LAMMPS on 1 and 2 MPI ranks, three repetitions of each
# in one go, interleaved (so a change in the machine's load falls on every code alike). Prints a
# markdown table of medians per size. Not a test.
#   bench/run_dem_bench.sh [steps] [sizes]
# steps: of the 4000-grain packing (default 10000); a size of N grains runs steps * 4000 / N
# steps, so that every run takes about as long. sizes: "4000 32000" by default (the shipped
# 500-grain packing replicated 2x2x2 and 4x4x4).
# GRANET_DEM_BASELINE=/path/to/dem_bench adds a code to every repetition: a dem_bench built from
# another commit (with LD_LIBRARY_PATH pointing at its libraries; a wrapper script will do), on
# one thread, so that a change to the engine is measured before and after in the same run.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
steps=${1:-10000}
sizes=${2:-4000 32000}
"$root/tools/setup.sh" > /dev/null
command -v lmp > /dev/null || apt-get install -y lammps > /dev/null
work=$build/bench/dem
mkdir -p "$work"
export OMP_NUM_THREADS=1
mpi=(mpiexec --allow-run-as-root --oversubscribe -np 2)
baseline=${GRANET_DEM_BASELINE:-}

peak_kb() { awk '/Maximum resident set size/ {print $6}' "$1"; }
rate_of() { echo "$1" | sed -E 's/.*"particle_steps_per_second":([0-9.e+-]+).*/\1/'; }
field_of() { echo "$1" | sed -E "s/.*\"$2\":([0-9.e+-]+).*/\1/"; }
median() { printf '%s\n' "$@" | sort -g | sed -n 2p; }

# One repetition of a code, appended to rates[NAME] and memory[NAME]:
#   run_granet NAME BINARY THREADS|- PACKING STEPS; run_lammps NAME RANKS INPUT GRAINS STEPS
declare -A rates memory
record() { rates[$1]="${rates[$1]:-} $2"; memory[$1]="${memory[$1]:-} $3"; }
run_granet() {
  local line
  local threads=("$3")
  [ "$3" = - ] && threads=()  # a baseline from before --threads: one thread, unasked
  line=$(/usr/bin/time -v -o "$work/time.txt" "$2" run "$4" "$5" "${threads[@]}")
  record "$1" "$(rate_of "$line")" "$(peak_kb "$work/time.txt")"
  last_line=$line
}
run_lammps() {
  local launcher=()
  if [ "$2" -gt 1 ]; then launcher=("${mpi[@]}"); fi
  /usr/bin/time -v -o "$work/time.txt" "${launcher[@]}" lmp -in "$3" -log none > "$work/lammps.out"
  local loop
  loop=$(awk '/^Loop time of/ {print $4}' "$work/lammps.out")
  record "$1" "$(awk -v s="$5" -v n="$4" -v t="$loop" 'BEGIN {printf "%.6g", s * n / t}')" "$(peak_kb "$work/time.txt")"
}

for n in $sizes; do
  times=$(awk -v n="$n" 'BEGIN {printf "%d", (n / 500) ^ (1 / 3) + 0.5}')
  grains=$((500 * times * times * times))
  run_steps=$((steps * 4000 / grains))
  packing=$work/dense$grains
  "$build/bench/dem_bench" prepare "$root/data/examples/perturbed_fcc_500.txt" \
    "$packing.h5" "$packing.lmp" "$times"
  rates=() memory=()
  for repetition in 1 2 3; do
    if [ -n "$baseline" ]; then run_granet baseline "$baseline" - "$packing.h5" "$run_steps"; fi
    run_granet granet1 "$build/bench/dem_bench" 1 "$packing.h5" "$run_steps"
    run_granet granet2 "$build/bench/dem_bench" 2 "$packing.h5" "$run_steps"
    dt=$(field_of "$last_line" time_step) skin=$(field_of "$last_line" skin) contacts=$(field_of "$last_line" contacts)
    cat > "$work/bench.in" <<LMP
units si
atom_style sphere
atom_modify map array
boundary p p p
comm_modify vel yes
newton on
read_data $packing.lmp
pair_style granular
pair_coeff * * hertz/material 7e10 0.5 0.3 tangential mindlin NULL 1.0 0.3 damping tsuji
neighbor $skin bin
neigh_modify delay 0 every 1 check yes
fix integrate all nve/sphere
timestep $dt
thermo $run_steps
run $run_steps
LMP
    run_lammps lammps1 1 "$work/bench.in" "$grains" "$run_steps"
    run_lammps lammps2 2 "$work/bench.in" "$grains" "$run_steps"
  done
  # shellcheck disable=SC2086
  l1=$(median ${rates[lammps1]}) l2=$(median ${rates[lammps2]})
  echo
  echo "$grains grains, $contacts contacts, $run_steps steps, time step $dt s, skin $skin m, 3 repetitions"
  echo
  echo "| code | threads / ranks | particle-steps/s (median of 3) | runs | peak MB | / LAMMPS 1 rank | / LAMMPS same count |"
  echo "|---|---|---|---|---|---|---|"
  row() {  # NAME LABEL COUNT SAME
    # shellcheck disable=SC2086
    local r m
    r=$(median ${rates[$1]}) m=$(median ${memory[$1]})
    awk -v label="$2" -v count="$3" -v r="$r" -v m="$m" -v runs="${rates[$1]}" -v l1="$l1" -v same="$4" 'BEGIN {
      n = split(runs, each, " ")
      list = ""
      for (k = 1; k <= n; ++k) list = list (k > 1 ? ", " : "") sprintf("%.2f", each[k] / 1e6)
      printf "| %s | %s | %.2f M | %s M | %.0f | %.2f | %.2f |\n", label, count, r / 1e6, list, m / 1024, r / l1, r / same
    }'
  }
  row granet1 granet 1 "$l1"
  row granet2 granet 2 "$l2"
  row lammps1 "LAMMPS (pair granular, newton on)" 1 "$l1"
  row lammps2 "LAMMPS (pair granular, newton on)" 2 "$l2"
  if [ -n "$baseline" ]; then
    row baseline "baseline ($baseline)" 1 "$l1"
    # shellcheck disable=SC2086
    awk -v g="$(median ${rates[granet1]})" -v b="$(median ${rates[baseline]})" \
      'BEGIN {printf "\ngranet (1 thread) / baseline: %.3f\n", g / b}'
  fi
done
