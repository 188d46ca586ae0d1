// A program outside granet that computes moduli through the installed package: an FCC crystal
// under isotropic compression, whose moduli have a closed form (a Bravais lattice relaxes
// affinely): C11 = 2 (K_N + K_T) / a, C12 = (K_N - K_T) / a, C44 = (K_N + K_T) / a.
#include <mpi.h>

#include <cmath>
#include <cstdio>

#include <granet/core/hertz_mindlin.hpp>
#include <granet/network/contact_network.hpp>
#include <granet/solvers/moduli.hpp>
#include <granet/solvers/trilinos_session.hpp>

namespace {

/// 2 x 2 x 2 cubic cells of diameter-d grains overlapping by d * overlap at each contact.
granet::Packing fcc(double d, double overlap) {
  granet::Packing packing;
  const double a = std::sqrt(2.0) * d * (1.0 - overlap);
  packing.cell = granet::Cell::orthogonal(2 * a, 2 * a, 2 * a);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  long id = 0;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z)
        for (const auto& o : basis)
          packing.add_grain(++id, Eigen::Vector3d(x + o[0] + 0.25, y + o[1] + 0.25, z + o[2] + 0.25) * a, d);
  return packing;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int status = 1;
  {
    granet::solvers::TrilinosSession trilinos(&argc, &argv);
    const double d = 1e-3, overlap = 1e-3, a = std::sqrt(2.0) * d * (1.0 - overlap);
    const granet::Packing packing = fcc(d, overlap);
    const auto network = granet::network::build_contact_network(packing);
    const auto report = granet::solvers::compute_moduli(MPI_COMM_WORLD, packing, network, {});
    const granet::HertzMindlinLaw law(packing.material);
    const double kn = law.normal_stiffness(d, d * overlap), kt = law.tangential_stiffness(kn);
    const double expected[3] = {2 * (kn + kt) / a, (kn - kt) / a, (kn + kt) / a};
    const double computed[3] = {report.moduli(0, 0), report.moduli(0, 1), report.moduli(3, 3)};
    double worst = 0.0;
    for (int k = 0; k < 3; ++k) worst = std::fmax(worst, std::fabs(computed[k] / expected[k] - 1.0));
    std::printf("consumer: %zu grains, C11 %.10g C12 %.10g C44 %.10g Pa, largest relative error %.1e\n",
                report.n_nodes, computed[0], computed[1], computed[2], worst);
    status = worst < 1e-10 ? 0 : 1;  // the direct solve is exact to round-off
  }
  MPI_Finalize();
  return status;
}
