# Sourced by the scale benchmarks (run_scale_bench.sh, run_scale_modes_bench.sh) after they set
# `cell` and `times`: the environment of one process per core, a work directory removed at exit,
# and $replica, the cell replicated `times` times. Sets root, build, granet, work, replica.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
granet=$build/apps/granet
# BENCH_BLAS_THREADS: OpenBLAS threads of each process (1 unless set: one rank per core).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
export OPENBLAS_NUM_THREADS=${BENCH_BLAS_THREADS:-1}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Open MPI session directories of its own: a shared /tmp/ompi.* being cleaned by other jobs
# makes a singleton MPI_Init fail now and then on this machine.
export OMPI_MCA_orte_tmpdir_base=$work
replica=$work/replica.h5
"$granet" replicate "$cell" --times $times --out "$replica" > /dev/null
