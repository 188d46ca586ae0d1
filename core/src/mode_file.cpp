#include "granet/core/mode_file.hpp"

#include "granet/core/packing_io.hpp"
#include "granet/version.hpp"
#include "hdf5_handles.hpp"

namespace granet {

using detail::H5Location;
using detail::Hid;

void write_mode_file(const std::string& path, const ModeFile& m) {
  const hsize_t modes = m.n_modes(), grains = m.grain_id.size(), per = static_cast<hsize_t>(m.dofs_per_grain);
  GRANET_REQUIRE(m.omega.size() == modes && m.participation.size() == modes && m.rotational_share.size() == modes &&
                     m.vectors.size() == modes * grains * per,
                 path + ": inconsistent mode data");
  write_atomically(path, [&](const std::string& temporary) {
    detail::QuietHdf5Errors quiet;
    Hid file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    GRANET_REQUIRE(file.valid(), temporary + ": cannot create HDF5 file");
    detail::write_attribute(file.get(), "format", std::string("granet-modes"));
    detail::write_attribute(file.get(), "granet_version", std::string(version_string));
    const H5Location root{file.get(), path, "/"};
    Hid group = detail::create_group(root, "modes");
    detail::write_attribute(group.get(), "problem", m.problem);
    detail::write_attribute(group.get(), "method", m.method);
    detail::write_attribute(group.get(), "springs", m.springs);
    detail::write_attribute(group.get(), "dofs_per_grain", static_cast<long long>(m.dofs_per_grain));
    const H5Location at{group.get(), path, "/modes"};
    std::vector<long long> ids(m.grain_id.begin(), m.grain_id.end());
    detail::write_int64s(at, "grain_id", ids.data(), {grains});
    detail::write_doubles(at, "eigenvalue", m.eigenvalue.data(), {modes});
    detail::write_doubles(at, "omega", m.omega.data(), {modes});
    detail::write_doubles(at, "participation", m.participation.data(), {modes});
    detail::write_doubles(at, "rotational_share", m.rotational_share.data(), {modes});
    detail::write_doubles(at, "vectors", m.vectors.data(), {modes, grains, per});
    GRANET_REQUIRE(H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0, temporary + ": flush failed");
  });
}

ModeFile read_mode_file(const std::string& path) {
  detail::QuietHdf5Errors quiet;
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  GRANET_REQUIRE(file.valid(), path + ": cannot open as HDF5");
  const H5Location root{file.get(), path, "/"};
  GRANET_REQUIRE(detail::has_link(root, "modes"), path + ": no /modes group (not a granet modes file)");
  Hid group = detail::open_group(root, "modes");
  const H5Location at{group.get(), path, "/modes"};
  ModeFile m;
  m.problem = detail::read_string_attribute(group.get(), "problem", at.where("problem"));
  m.method = detail::read_string_attribute(group.get(), "method", at.where("method"));
  m.springs = detail::read_string_attribute(group.get(), "springs", at.where("springs"));
  m.dofs_per_grain = static_cast<int>(detail::read_int_attribute(group.get(), "dofs_per_grain", at.where("dofs_per_grain")));
  std::vector<hsize_t> grains{0}, modes{0};
  const auto ids = detail::read_int64s(at, "grain_id", grains);
  m.grain_id.assign(ids.begin(), ids.end());
  m.eigenvalue = detail::read_doubles(at, "eigenvalue", modes);
  std::vector<hsize_t> same{modes[0]};
  m.omega = detail::read_doubles(at, "omega", same);
  m.participation = detail::read_doubles(at, "participation", same);
  m.rotational_share = detail::read_doubles(at, "rotational_share", same);
  std::vector<hsize_t> shape{modes[0], grains[0], static_cast<hsize_t>(m.dofs_per_grain)};
  m.vectors = detail::read_doubles(at, "vectors", shape);
  return m;
}

}  // namespace granet
