// Plain text packings: "L1 L2 L3" on the first data line, then "id x y z diameter" per grain.
// Lines starting with '#' (after blanks) and blank lines are ignored.
#include <cstdio>
#include <fstream>
#include <iomanip>

#include "granet/core/error.hpp"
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
      GRANET_REQUIRE(fields.size() == 3,
                     text.where(k, "cell") + ": expected 3 cell lengths 'L1 L2 L3', found " +
                         std::to_string(fields.size()) + " fields");
      const char* names[3] = {"L1", "L2", "L3"};
      double length[3];
      for (int d = 0; d < 3; ++d) {
        length[d] = parse_double(fields[d], text.where(k, names[d]));
        GRANET_REQUIRE(length[d] > 0.0, text.where(k, names[d]) + ": cell length must be positive");
      }
      packing.cell = Cell::orthogonal(length[0], length[1], length[2]);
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

void write_plain_text(const std::string& path, const Packing& packing) {
  GRANET_REQUIRE(packing.cell.is_orthogonal(), path + ": the plain text format holds orthogonal cells only");
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary);
    GRANET_CHECK_IO(out, temporary + ": cannot open for writing");
    out << std::setprecision(17);
    out << "# granet plain text packing: first line L1 L2 L3, then id x y z diameter (SI units)\n";
    const Eigen::Vector3d lengths = packing.cell.h().diagonal();
    out << lengths[0] << ' ' << lengths[1] << ' ' << lengths[2] << '\n';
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
