// The DEM benchmark of docs/benchmarks.md (driven by bench/run_dem_bench.sh):
//   dem_bench prepare SMALL OUT.h5 OUT.lmp [TIMES]
//       a dense packing in equilibrium (the shipped 500-grain packing relaxed without friction
//       at 100 kPa, replicated TIMES^3 times: 2 gives 4000 grains, the default, 4 gives 32 000)
//       and the same grains as a LAMMPS data file
//   dem_bench run PACKING.h5 STEPS [THREADS]
//       granet's engine on it for STEPS steps at fixed cell with THREADS force-loop threads
//       (default 0, automatic): one JSON line with the rate and the time step and skin used,
//       which the script hands to LAMMPS
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "granet/dynamics/relaxation.hpp"

using namespace granet;

namespace {

Packing replicate(const Packing& p, int times) {
  Packing out;
  out.material = p.material;
  const Eigen::Matrix3d h = p.cell.h();
  out.cell = Cell(h * times, p.cell.origin());
  std::int64_t id = 1;
  for (int a = 0; a < times; ++a)
    for (int b = 0; b < times; ++b)
      for (int c = 0; c < times; ++c)
        for (std::size_t k = 0; k < p.n_grains(); ++k)
          out.add_grain(id++, p.position[k] + h * Eigen::Vector3d(a, b, c), p.diameter[k]);
  return out;
}

void write_lammps_data(const std::string& path, const Packing& p) {
  std::ofstream out(path);
  out.precision(17);
  const Eigen::Vector3d o = p.cell.origin(), w = p.cell.widths();
  out << "granet benchmark packing\n\n" << p.n_grains() << " atoms\n1 atom types\n\n";
  out << o[0] << ' ' << o[0] + w[0] << " xlo xhi\n" << o[1] << ' ' << o[1] + w[1] << " ylo yhi\n"
      << o[2] << ' ' << o[2] + w[2] << " zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t k = 0; k < p.n_grains(); ++k)
    out << p.id[k] << " 1 " << p.diameter[k] << ' ' << p.material.density << ' ' << p.position[k][0] << ' '
        << p.position[k][1] << ' ' << p.position[k][2] << '\n';
}

double peak_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "prepare" && (argc == 5 || argc == 6)) {
      const int times = argc == 6 ? std::stoi(argv[5]) : 2;
      Packing small = read_packing(argv[2]).packing;
      small.material.friction = 0.0;  // frictionless: no tangential history to replicate
      dynamics::Engine engine(small, dynamics::EngineParameters{}, dynamics::CellControl::isotropic(1e5));
      dynamics::RelaxationOptions options;
      options.criteria.force = options.criteria.torque = 1e-6;
      const auto result = dynamics::relax(engine, options);
      if (!result.converged) throw std::runtime_error("prepare: the 500-grain packing did not equilibrate");
      Packing big = replicate(engine.packing(), times);
      big.material.friction = 0.3;
      write_granet_hdf5(argv[3], big);
      write_lammps_data(argv[4], big);
      std::fprintf(stderr, "prepared %zu grains (relaxed in %lld steps)\n", big.n_grains(),
                   static_cast<long long>(result.steps));
      return 0;
    }
    if (mode == "run" && (argc == 4 || argc == 5)) {
      const Packing p = read_packing(argv[2]).packing;
      const long steps = std::stol(argv[3]);
      dynamics::EngineParameters parameters;
      if (argc == 5) parameters.threads = static_cast<unsigned>(std::stoul(argv[4]));
      dynamics::Engine engine(p, parameters, dynamics::CellControl::fixed());
      const double dt = engine.time_step();
      const auto start = std::chrono::steady_clock::now();
      engine.run(steps);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      double smallest = p.diameter[0];
      for (double d : p.diameter) smallest = std::min(smallest, d);
      const nlohmann::json out = {{"code", "granet"},
                                  {"grains", p.n_grains()},
                                  {"steps", steps},
                                  {"seconds", seconds},
                                  {"particle_steps_per_second", static_cast<double>(steps) * p.n_grains() / seconds},
                                  {"time_step", dt},
                                  {"skin", engine.parameters().skin_fraction * smallest},
                                  {"contacts", engine.n_contacts()},
                                  {"threads", engine.n_threads()},
                                  {"rebuilds", engine.n_neighbour_rebuilds()},
                                  {"peak_memory_mb", peak_mb()}};
      std::cout << out.dump() << std::endl;
      return 0;
    }
    std::cerr << "usage: dem_bench prepare SMALL OUT.h5 OUT.lmp [TIMES] | dem_bench run PACKING.h5 STEPS [THREADS]\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "dem_bench: " << e.what() << '\n';
    return 1;
  }
}
