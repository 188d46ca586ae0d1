// The grains of a granet HDF5 packing read by every MPI rank whole (what `granet moduli` does on
// several ranks today: read, validate, wrap, spatial order, home flags) and read in parts
// (network/grain_part.hpp: each rank reads its rows, the ranks send each grain to its home
// rank and halo). On each rank: wall time, the bytes of the per-grain arrays held afterwards, and
// the peak resident memory of the process (one reading a process, so that each peak is its own;
// bench/run_grain_read_bench.sh runs both side by side).
//
//   mpiexec -np 2 build/bench/grain_read_bench whole|part PACKING.h5
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "granet/network/grain_part.hpp"
#include "granet/network/grain_partition.hpp"

namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// Peak resident memory of the process [bytes] (VmHWM of /proc/self/status).
double peak_resident_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return 1024.0 * std::stod(line.substr(6));
  return -1.0;
}

template <class T>
double bytes_of(const std::vector<T>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

double bytes_of(const std::vector<bool>& v) { return static_cast<double>(v.capacity() / 8); }

double grain_bytes(const granet::Packing& p) {
  return bytes_of(p.id) + bytes_of(p.position) + bytes_of(p.diameter) + bytes_of(p.velocity) +
         bytes_of(p.angular_velocity) + bytes_of(p.reported_force) + bytes_of(p.contacts_kept_for);
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string mode = argc == 3 ? argv[1] : "";
  if (mode != "whole" && mode != "part") {
    if (rank == 0) std::fprintf(stderr, "usage: grain_read_bench whole|part PACKING.h5\n");
    MPI_Finalize();
    return 2;
  }
  const std::string path = argv[2];
  nlohmann::json out;
  out["ranks"] = size;
  out["rank"] = rank;
  out["mode"] = mode;
  const double baseline = peak_resident_bytes();
  MPI_Barrier(MPI_COMM_WORLD);
  const double start = now();
  if (mode == "part") {
    const granet::network::GrainPart part = granet::network::read_grain_part(MPI_COMM_WORLD, path, -1, {});
    out["seconds"] = now() - start;
    out["grains"] = part.n_grains;
    out["held"] = part.n_held();
    out["held_bytes"] = grain_bytes(part.packing) + bytes_of(part.global) + bytes_of(part.home) +
                        bytes_of(part.owner) + bytes_of(part.shift);
  } else {
    granet::Packing whole = granet::read_granet_hdf5_state(path, -1, granet::StoredContactsRead::later).packing;
    whole.validate(path);
    whole.wrap_into_cell();
    const std::vector<bool> home = granet::network::home_grains(granet::network::spatial_order(whole), rank, size);
    out["seconds"] = now() - start;
    out["grains"] = whole.n_grains();
    out["held"] = whole.n_grains();
    out["held_bytes"] = grain_bytes(whole) + bytes_of(home);
  }
  out["baseline_peak_bytes"] = baseline;
  out["peak_bytes"] = peak_resident_bytes();
  // One line per rank, in rank order.
  for (int r = 0; r < size; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    if (r == rank) std::printf("%s\n", out.dump().c_str());
    std::fflush(stdout);
  }
  MPI_Finalize();
  return 0;
}
