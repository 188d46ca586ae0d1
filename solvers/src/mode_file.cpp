#include "granet/solvers/mode_file.hpp"

#include "granet/core/packing_io.hpp"
#include "granet/version.hpp"
#include "hdf5_handles.hpp"  // core/src, through granet_core_hdf5

namespace granet::solvers {

namespace hdf5 = granet::detail;
using hdf5::H5Location;
using hdf5::Hid;

void write_mode_file(const std::string& path, const ModeFile& m) {
  const hsize_t modes = m.n_modes(), grains = m.grain_id.size(), per = static_cast<hsize_t>(m.dofs_per_grain);
  GRANET_ASSERT(m.omega.size() == modes && m.participation.size() == modes && m.rotational_share.size() == modes &&
                     m.vectors.size() == modes * grains * per,
                 path + ": inconsistent mode data");
  write_atomically(path, [&](const std::string& temporary) {
    hdf5::QuietHdf5Errors quiet;
    Hid file = hdf5::create_file_in_memory(temporary);
    hdf5::write_attribute(file.get(), "format", std::string("granet-modes"));
    hdf5::write_attribute(file.get(), "granet_version", std::string(version_string));
    const H5Location root{file.get(), path, "/"};
    Hid group = hdf5::create_group(root, "modes");
    hdf5::write_attribute(group.get(), "problem", m.problem);
    hdf5::write_attribute(group.get(), "method", m.method);
    hdf5::write_attribute(group.get(), "springs", m.springs);
    hdf5::write_attribute(group.get(), "dofs_per_grain", static_cast<long long>(m.dofs_per_grain));
    const H5Location at{group.get(), path, "/modes"};
    std::vector<long long> ids(m.grain_id.begin(), m.grain_id.end());
    hdf5::write_int64s(at, "grain_id", ids.data(), {grains});
    hdf5::write_doubles(at, "eigenvalue", m.eigenvalue.data(), {modes});
    hdf5::write_doubles(at, "omega", m.omega.data(), {modes});
    hdf5::write_doubles(at, "participation", m.participation.data(), {modes});
    hdf5::write_doubles(at, "rotational_share", m.rotational_share.data(), {modes});
    hdf5::write_doubles(at, "vectors", m.vectors.data(), {modes, grains, per});
    hdf5::write_file_image(file.get(), temporary);
  });
}

ModeFile read_mode_file(const std::string& path) {
  hdf5::QuietHdf5Errors quiet;
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  GRANET_REQUIRE(file.valid(), path + ": cannot open as HDF5");
  const H5Location root{file.get(), path, "/"};
  GRANET_REQUIRE(hdf5::has_link(root, "modes"), path + ": no /modes group (not a granet modes file)");
  Hid group = hdf5::open_group(root, "modes");
  const H5Location at{group.get(), path, "/modes"};
  ModeFile m;
  m.problem = hdf5::read_string_attribute(group.get(), "problem", at.where("problem"));
  m.method = hdf5::read_string_attribute(group.get(), "method", at.where("method"));
  m.springs = hdf5::read_string_attribute(group.get(), "springs", at.where("springs"));
  const long long dofs = hdf5::read_int_attribute(group.get(), "dofs_per_grain", at.where("dofs_per_grain"));
  // Checked before it shapes the read: 0 would let "vectors" have any third extent.
  GRANET_REQUIRE(dofs == 3 || dofs == 6,
                 at.where("dofs_per_grain") + ": must be 3 or 6, found " + std::to_string(dofs));
  m.dofs_per_grain = static_cast<int>(dofs);
  std::vector<hsize_t> grains{0}, modes{0};
  const auto ids = hdf5::read_int64s(at, "grain_id", grains);
  m.grain_id.assign(ids.begin(), ids.end());
  m.eigenvalue = hdf5::read_doubles(at, "eigenvalue", modes);
  std::vector<hsize_t> same{modes[0]};
  m.omega = hdf5::read_doubles(at, "omega", same);
  m.participation = hdf5::read_doubles(at, "participation", same);
  m.rotational_share = hdf5::read_doubles(at, "rotational_share", same);
  std::vector<hsize_t> shape{modes[0], grains[0], static_cast<hsize_t>(m.dofs_per_grain)};
  m.vectors = hdf5::read_doubles(at, "vectors", shape);
  // An extent of 0 in a shape means "any": a file without modes or grains must have empty
  // arrays throughout, checked here.
  const std::size_t n = m.n_modes();
  GRANET_REQUIRE(m.omega.size() == n && m.participation.size() == n && m.rotational_share.size() == n &&
                     m.vectors.size() == n * m.grain_id.size() * static_cast<std::size_t>(dofs),
                 path + ": /modes: array sizes do not match " + std::to_string(n) + " modes of " +
                     std::to_string(m.grain_id.size()) + " grains");
  return m;
}

}  // namespace granet::solvers
