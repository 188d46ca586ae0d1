// LAMMPS / LIGGGHTS `dump custom` text files (https://docs.lammps.org/dump.html).
// Each frame: ITEM: TIMESTEP, ITEM: NUMBER OF ATOMS, ITEM: BOX BOUNDS <flags>, ITEM: ATOMS <columns>.
#include <algorithm>
#include <array>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>

#include "granet/core/error.hpp"
#include "granet/core/lammps_frame.hpp"
#include "granet/core/packing_io.hpp"
#include "text_lines.hpp"

namespace granet {
namespace {

using detail::parse_double;
using detail::parse_integer;
using detail::split_fields;
using detail::TextLines;

bool starts_with(const std::string& line, std::string_view prefix) {
  return line.compare(0, prefix.size(), prefix) == 0;
}

/// Column indices of the ATOMS header; -1 where absent.
struct AtomColumns {
  int id = -1, type = -1, radius = -1, diameter = -1;
  std::array<int, 3> position{-1, -1, -1};
  bool scaled = false;
  std::array<int, 3> velocity{-1, -1, -1}, omega{-1, -1, -1}, force{-1, -1, -1};
  std::size_t count = 0;
};

AtomColumns parse_atom_header(const TextLines& text, std::size_t k) {
  const auto fields = split_fields(text.line(k));  // "ITEM:" "ATOMS" col...
  AtomColumns c;
  c.count = fields.size() - 2;
  std::set<std::string_view> seen;
  const char axis[3] = {'x', 'y', 'z'};
  bool any_scaled = false, any_unscaled = false;
  for (std::size_t f = 2; f < fields.size(); ++f) {
    const std::string_view name = fields[f];
    GRANET_REQUIRE(seen.insert(name).second, text.where(k, "ATOMS") + ": column '" + std::string(name) + "' appears twice");
    const int col = static_cast<int>(f - 2);
    if (name == "id") c.id = col;
    else if (name == "type") c.type = col;
    else if (name == "radius") c.radius = col;
    else if (name == "diameter") c.diameter = col;
    for (int d = 0; d < 3; ++d) {
      const std::string a(1, axis[d]);
      if (name == a || name == a + "u") { c.position[d] = col; any_unscaled = true; }
      if (name == a + "s" || name == a + "su") { c.position[d] = col; any_scaled = true; }
      if (name == "v" + a) c.velocity[d] = col;
      if (name == "omega" + a) c.omega[d] = col;
      if (name == "f" + a) c.force[d] = col;
    }
  }
  GRANET_REQUIRE(!(any_scaled && any_unscaled),
                 text.where(k, "ATOMS") + ": mixes scaled (xs) and unscaled (x) coordinates");
  c.scaled = any_scaled;
  GRANET_REQUIRE(c.id >= 0, text.where(k, "ATOMS") + ": missing column 'id'");
  for (int d = 0; d < 3; ++d) {
    GRANET_REQUIRE(c.position[d] >= 0, text.where(k, "ATOMS") + ": missing column '" + std::string(1, axis[d]) + "'");
  }
  GRANET_REQUIRE(c.radius >= 0 || c.diameter >= 0,
                 text.where(k, "ATOMS") + ": missing column 'radius' (or 'diameter')");
  return c;
}

bool complete(const std::array<int, 3>& columns) {
  return columns[0] >= 0 && columns[1] >= 0 && columns[2] >= 0;
}

/// Index of the next non-blank line at or after k, or `end`.
std::size_t next_line(const TextLines& text, std::size_t k, std::size_t end) {
  while (k < end && split_fields(text.line(k)).empty()) ++k;
  return k;
}

std::size_t expect_item(const TextLines& text, std::size_t k, std::size_t end, std::string_view item) {
  k = next_line(text, k, end);
  GRANET_REQUIRE(k < end, text.path() + ": frame ends before 'ITEM: " + std::string(item) + "' (file truncated?)");
  GRANET_REQUIRE(starts_with(text.line(k), "ITEM: " + std::string(item)),
                 text.where(k) + ": expected 'ITEM: " + std::string(item) + "', found '" + text.line(k) + "'");
  return k;
}

Cell parse_box(const TextLines& text, std::size_t header, std::size_t end) {
  const auto fields = split_fields(text.line(header));  // ITEM: BOX BOUNDS [xy xz yz] f f f
  std::vector<std::string_view> flags(fields.begin() + 3, fields.end());
  const bool triclinic = !flags.empty() && flags[0] == "xy";
  if (triclinic) flags.erase(flags.begin(), flags.begin() + std::min<std::size_t>(3, flags.size()));
  GRANET_REQUIRE(flags.size() == 3, text.where(header, "BOX BOUNDS") + ": expected three boundary flags (pp pp pp)");
  const char* axis[3] = {"x", "y", "z"};
  for (int d = 0; d < 3; ++d) {
    GRANET_REQUIRE(flags[d] == "pp", text.where(header, "BOX BOUNDS") + ": boundary '" + std::string(flags[d]) +
                                         "' in " + axis[d] + " is not periodic; granet needs a fully periodic box (pp pp pp)");
  }
  Eigen::Vector3d lo, hi, tilt = Eigen::Vector3d::Zero();  // tilt: xy, xz, yz
  for (int d = 0; d < 3; ++d) {
    const std::size_t k = header + 1 + d;
    GRANET_REQUIRE(k < end, text.where(header, "BOX BOUNDS") + ": missing bounds line (file truncated?)");
    const auto b = split_fields(text.line(k));
    GRANET_REQUIRE(b.size() == (triclinic ? 3u : 2u),
                   text.where(k, "BOX BOUNDS") + ": expected " + (triclinic ? "'lo hi tilt'" : "'lo hi'"));
    lo[d] = parse_double(b[0], text.where(k, std::string(axis[d]) + "lo"));
    hi[d] = parse_double(b[1], text.where(k, std::string(axis[d]) + "hi"));
    if (triclinic) tilt[d] = parse_double(b[2], text.where(k, d == 0 ? "xy" : d == 1 ? "xz" : "yz"));
  }
  // A triclinic dump gives the bounding box of the tilted cell (LAMMPS's "Triclinic
  // (non-orthogonal) simulation boxes"): the cell's own bounds are found by removing the tilts.
  const double xy = tilt[0], xz = tilt[1], yz = tilt[2];
  lo[0] -= std::min({0.0, xy, xz, xy + xz});
  hi[0] -= std::max({0.0, xy, xz, xy + xz});
  lo[1] -= std::min(0.0, yz);
  hi[1] -= std::max(0.0, yz);
  for (int d = 0; d < 3; ++d)
    GRANET_REQUIRE(hi[d] > lo[d], text.where(header + 1 + d, "BOX BOUNDS") + ": " + axis[d] + "hi must exceed " + axis[d] +
                                      "lo (after the tilts are removed)");
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  h(0, 0) = hi[0] - lo[0];
  h(1, 1) = hi[1] - lo[1];
  h(2, 2) = hi[2] - lo[2];
  h(0, 1) = xy;
  h(0, 2) = xz;
  h(1, 2) = yz;
  return Cell(h, lo);
}

Packing parse_frame(const TextLines& text, std::size_t begin, std::size_t end) {
  std::size_t k = begin + 1;
  k = next_line(text, k, end);
  GRANET_REQUIRE(k < end, text.where(begin) + ": missing timestep value (file truncated?)");
  parse_integer(split_fields(text.line(k)).at(0), text.where(k, "TIMESTEP"));
  k = expect_item(text, k + 1, end, "NUMBER OF ATOMS");
  const std::size_t count_line = next_line(text, k + 1, end);
  GRANET_REQUIRE(count_line < end, text.where(k) + ": missing atom count (file truncated?)");
  const std::int64_t n_atoms = parse_integer(split_fields(text.line(count_line)).at(0), text.where(count_line, "NUMBER OF ATOMS"));
  GRANET_REQUIRE(n_atoms > 0, text.where(count_line, "NUMBER OF ATOMS") + ": must be positive");
  k = expect_item(text, count_line + 1, end, "BOX BOUNDS");
  Packing packing;
  packing.cell = parse_box(text, k, end);
  k = expect_item(text, k + 4, end, "ATOMS");
  const AtomColumns c = parse_atom_header(text, k);
  const bool has_velocity = complete(c.velocity), has_omega = complete(c.omega), has_force = complete(c.force);
  const Eigen::Vector3d lo = packing.cell.origin();
  std::size_t line = k + 1;
  detail::IdLines ids;
  for (std::int64_t a = 0; a < n_atoms; ++a, ++line) {
    GRANET_REQUIRE(line < end, text.where(k, "ATOMS") + ": expected " + std::to_string(n_atoms) + " atom lines, found " +
                                   std::to_string(a) + " (file truncated?)");
    const auto f = split_fields(text.line(line));
    GRANET_REQUIRE(f.size() == c.count, text.where(line) + ": expected " + std::to_string(c.count) +
                                            " columns, found " + std::to_string(f.size()));
    auto value = [&](int col, const char* name) { return parse_double(f[col], text.where(line, name)); };
    const std::int64_t grain_id = parse_integer(f[c.id], text.where(line, "id"));
    ids.add(grain_id, text, line);
    Eigen::Vector3d r(value(c.position[0], "x"), value(c.position[1], "y"), value(c.position[2], "z"));
    if (c.scaled) r = lo + packing.cell.h() * r;  // xs ys zs: fractional coordinates
    const double diameter = c.radius >= 0 ? 2.0 * value(c.radius, "radius") : value(c.diameter, "diameter");
    GRANET_REQUIRE(diameter > 0.0, text.where(line, c.radius >= 0 ? "radius" : "diameter") + ": must be positive");
    if (c.type >= 0) parse_integer(f[c.type], text.where(line, "type"));  // one material for all types
    packing.add_grain(grain_id, r, diameter);
    if (has_velocity) packing.velocity.back() = {value(c.velocity[0], "vx"), value(c.velocity[1], "vy"), value(c.velocity[2], "vz")};
    if (has_omega) packing.angular_velocity.back() = {value(c.omega[0], "omegax"), value(c.omega[1], "omegay"), value(c.omega[2], "omegaz")};
    if (has_force) packing.reported_force.push_back({value(c.force[0], "fx"), value(c.force[1], "fy"), value(c.force[2], "fz")});
  }
  const std::size_t rest = next_line(text, line, end);
  GRANET_REQUIRE(rest == end || starts_with(text.line(rest), "ITEM:"),
                 text.where(rest) + ": more atom lines than NUMBER OF ATOMS (" + std::to_string(n_atoms) + ")");
  return packing;
}

}  // namespace

Packing read_lammps_dump(const std::string& path, long frame) {
  const TextLines text(path);
  std::vector<std::size_t> starts;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (starts_with(text.line(k), "ITEM: TIMESTEP")) starts.push_back(k);
  }
  GRANET_REQUIRE(!starts.empty(), path + ": no 'ITEM: TIMESTEP' line: not a LAMMPS dump, or empty");
  const long n_frames = static_cast<long>(starts.size());
  const long index = frame < 0 ? n_frames + frame : frame;
  GRANET_REQUIRE(index >= 0 && index < n_frames, path + ": frame " + std::to_string(frame) + " requested, the file has " +
                                                     std::to_string(n_frames) + " frame(s)");
  const std::size_t end = index + 1 < n_frames ? starts[index + 1] : text.size();
  return parse_frame(text, starts[index], end);
}

void write_lammps_dump(const std::string& path, const Packing& original, std::int64_t timestep) {
  // A tilted cell is written in LAMMPS's frame (a along x, b in the xy plane), rotated.
  const Packing packing = in_lammps_frame(original);
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary);
    GRANET_CHECK_IO(out, temporary + ": cannot open for writing");
    out << std::setprecision(17);
    const Eigen::Matrix3d& h = packing.cell.h();
    const Eigen::Vector3d lo = packing.cell.origin(), hi = lo + h.diagonal();
    out << "ITEM: TIMESTEP\n" << timestep << "\nITEM: NUMBER OF ATOMS\n" << packing.n_grains() << '\n';
    if (packing.cell.is_orthogonal()) {
      out << "ITEM: BOX BOUNDS pp pp pp\n";
      for (int d = 0; d < 3; ++d) out << lo[d] << ' ' << hi[d] << '\n';
    } else {
      const double xy = h(0, 1), xz = h(0, 2), yz = h(1, 2);
      out << "ITEM: BOX BOUNDS xy xz yz pp pp pp\n";
      out << lo[0] + std::min({0.0, xy, xz, xy + xz}) << ' ' << hi[0] + std::max({0.0, xy, xz, xy + xz}) << ' ' << xy
          << '\n';
      out << lo[1] + std::min(0.0, yz) << ' ' << hi[1] + std::max(0.0, yz) << ' ' << xz << '\n';
      out << lo[2] << ' ' << hi[2] << ' ' << yz << '\n';
    }
    const bool forces = !packing.reported_force.empty();
    out << "ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz" << (forces ? " fx fy fz" : "") << '\n';
    for (std::size_t k = 0; k < packing.n_grains(); ++k) {
      const auto& r = packing.position[k];
      const auto& v = packing.velocity[k];
      const auto& w = packing.angular_velocity[k];
      out << packing.id[k] << " 1 " << r[0] << ' ' << r[1] << ' ' << r[2] << ' ' << 0.5 * packing.diameter[k] << ' '
          << v[0] << ' ' << v[1] << ' ' << v[2] << ' ' << w[0] << ' ' << w[1] << ' ' << w[2];
      if (forces) {
        const auto& f = packing.reported_force[k];
        out << ' ' << f[0] << ' ' << f[1] << ' ' << f[2];
      }
      out << '\n';
    }
    out.close();
    GRANET_CHECK_IO(out, temporary + ": write failed");
  });
}

}  // namespace granet
