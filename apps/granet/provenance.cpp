#include "provenance.hpp"

#include <cstdio>
#include <optional>

#include "granet/version.hpp"

namespace granet::apps {
namespace {

/// "option" when given on the command line, else "file" for formats that store the material
/// (granet HDF5), else "default".
std::string source_of(const std::optional<double>& option, const ReadResult& read) {
  if (option) return "option";
  return read.format == PackingFormat::granet_hdf5 ? "file" : "default";
}

nlohmann::json located(const PackingOptions& options, const ReadResult& read) {
  nlohmann::json where = {{"file", options.path}, {"format", format_name(read.format)}};
  if (read.format == PackingFormat::granet_hdf5) {
    where["state"] = options.state;  // negative counts from the end
    where["label"] = read.label;
  } else if (read.format == PackingFormat::lammps_dump) {
    where["frame"] = options.frame;
  }
  return where;
}

}  // namespace

nlohmann::json provenance_json(const PackingOptions& options, const ReadResult& read) {
  const Material& m = read.packing.material;
  const MaterialOverride& o = options.material;
  nlohmann::json out = located(options, read);
  out["material"] = {{"E", {{"value", m.youngs_modulus}, {"source", source_of(o.youngs_modulus, read)}}},
                     {"nu", {{"value", m.poisson_ratio}, {"source", source_of(o.poisson_ratio, read)}}},
                     {"mu", {{"value", m.friction}, {"source", source_of(o.friction, read)}}},
                     {"density", {{"value", m.density}, {"source", source_of(o.density, read)}}}};
  out["granet_version"] = version_string;
  return out;
}

std::string provenance_line(const PackingOptions& options, const ReadResult& read) {
  const Material& m = read.packing.material;
  const MaterialOverride& o = options.material;
  std::string where = options.path + " (" + format_name(read.format);
  if (read.format == PackingFormat::granet_hdf5)
    where += ", state " + std::to_string(options.state) + (read.label.empty() ? "" : " \"" + read.label + "\"");
  if (read.format == PackingFormat::lammps_dump) where += ", frame " + std::to_string(options.frame);
  char material[256];
  std::snprintf(material, sizeof material, "E %.4g Pa (%s), nu %.4g (%s), mu %.4g (%s), rho %.4g kg/m^3 (%s)",
                m.youngs_modulus, source_of(o.youngs_modulus, read).c_str(), m.poisson_ratio,
                source_of(o.poisson_ratio, read).c_str(), m.friction, source_of(o.friction, read).c_str(), m.density,
                source_of(o.density, read).c_str());
  return where + "); " + material + "; granet " + version_string;
}

}  // namespace granet::apps
