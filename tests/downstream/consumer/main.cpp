// A program outside granet that builds a network through the installed package.
#include <cmath>
#include <cstdio>

#include <granet/network/contact_network.hpp>
#include <granet/network/state_summary.hpp>

int main() {
  granet::Packing packing;
  const double b = 0.999e-3, a = std::sqrt(2.0) * b;  // FCC, 2x2x2 cubic cells
  packing.cell = granet::Cell::orthogonal(2 * a, 2 * a, 2 * a);
  const double basis[4][3] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  long id = 0;
  for (int x = 0; x < 2; ++x)
    for (int y = 0; y < 2; ++y)
      for (int z = 0; z < 2; ++z)
        for (const auto& o : basis)
          packing.add_grain(++id, Eigen::Vector3d(x + o[0] + 0.25, y + o[1] + 0.25, z + o[2] + 0.25) * a, 1e-3);
  const auto network = granet::network::build_contact_network(packing);
  const auto summary = granet::network::summarize(packing, network);
  std::printf("consumer: %zu grains, z = %g\n", summary.n_grains, summary.coordination);
  return summary.coordination == 12.0 ? 0 : 1;
}
