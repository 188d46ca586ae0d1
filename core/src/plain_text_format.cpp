// Plain text packings: "L1 L2 L3" (or "L1 L2 L3 xy xz yz" for a tilted cell, LAMMPS's tilts) on
// the first data line, then "id x y z diameter" per grain.
// Lines starting with '#' (after blanks) and blank lines are ignored.
#include <cstdio>
#include <fstream>
#include <iomanip>

#include "granet/core/error.hpp"
#include "granet/core/lammps_frame.hpp"
#include "granet/core/packing_io.hpp"
#include "text_lines.hpp"

namespace granet {

using detail::is_blank_or_comment;
using detail::parse_double;
using detail::parse_integer;
using detail::split_fields;

Packing read_plain_text(const std::string& path) {
  const detail::TextLines text(path);
  Packing packing;
  bool have_cell = false;
  detail::IdLines ids;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (is_blank_or_comment(text.line(k))) continue;
    const auto fields = split_fields(text.line(k));
    if (!have_cell) {
      GRANET_REQUIRE(fields.size() == 3 || fields.size() == 6,
                     text.where(k, "cell") + ": expected 3 cell lengths 'L1 L2 L3' (or 'L1 L2 L3 xy xz yz'), found " +
                         std::to_string(fields.size()) + " fields");
      const char* names[6] = {"L1", "L2", "L3", "xy", "xz", "yz"};
      double value[6] = {0, 0, 0, 0, 0, 0};
      for (std::size_t d = 0; d < fields.size(); ++d) value[d] = parse_double(fields[d], text.where(k, names[d]));
      for (int d = 0; d < 3; ++d)
        GRANET_REQUIRE(value[d] > 0.0, text.where(k, names[d]) + ": cell length must be positive");
      Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
      h.diagonal() << value[0], value[1], value[2];
      h(0, 1) = value[3];
      h(0, 2) = value[4];
      h(1, 2) = value[5];
      packing.cell = Cell(h);
      have_cell = true;
      continue;
    }
    GRANET_REQUIRE(fields.size() == 5, text.where(k) + ": expected 5 fields 'id x y z diameter', found " +
                                           std::to_string(fields.size()));
    const std::int64_t grain_id = parse_integer(fields[0], text.where(k, "id"));
    ids.add(grain_id, text, k);
    const Eigen::Vector3d centre(parse_double(fields[1], text.where(k, "x")),
                                 parse_double(fields[2], text.where(k, "y")),
                                 parse_double(fields[3], text.where(k, "z")));
    const double diameter = parse_double(fields[4], text.where(k, "diameter"));
    GRANET_REQUIRE(diameter > 0.0, text.where(k, "diameter") + ": diameter must be positive");
    packing.add_grain(grain_id, centre, diameter);
  }
  GRANET_REQUIRE(have_cell, path + ": empty file: no cell line 'L1 L2 L3'");
  GRANET_REQUIRE(packing.n_grains() > 0, path + ": no grains after the cell line");
  return packing;
}

void write_plain_text(const std::string& path, const Packing& original) {
  // A tilted cell is written in LAMMPS's frame (a along x, b in the xy plane), rotated.
  const Packing packing = in_lammps_frame(original);
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary);
    GRANET_CHECK_IO(out, temporary + ": cannot open for writing");
    out << std::setprecision(17);
    const Eigen::Matrix3d& h = packing.cell.h();
    if (packing.cell.is_orthogonal()) {
      out << "# granet plain text packing: first line L1 L2 L3, then id x y z diameter (SI units)\n";
      out << h(0, 0) << ' ' << h(1, 1) << ' ' << h(2, 2) << '\n';
    } else {
      out << "# granet plain text packing: first line L1 L2 L3 xy xz yz (cell vectors (L1,0,0), (xy,L2,0), "
             "(xz,yz,L3)), then id x y z diameter (SI units)\n";
      out << h(0, 0) << ' ' << h(1, 1) << ' ' << h(2, 2) << ' ' << h(0, 1) << ' ' << h(0, 2) << ' ' << h(1, 2) << '\n';
    }
    // Positions are written relative to the cell origin, which this format fixes at 0.
    for (std::size_t k = 0; k < packing.n_grains(); ++k) {
      const Eigen::Vector3d r = packing.position[k] - packing.cell.origin();
      out << packing.id[k] << ' ' << r[0] << ' ' << r[1] << ' ' << r[2] << ' ' << packing.diameter[k] << '\n';
    }
    out.close();
    GRANET_CHECK_IO(out, temporary + ": write failed");
  });
}

}  // namespace granet
