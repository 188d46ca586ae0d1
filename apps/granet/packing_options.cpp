#include "packing_options.hpp"

#include "mpi_session.hpp"

#include "granet/core/error.hpp"

namespace granet::apps {

void PackingOptions::declare(CLI::App& command) {
  command.add_option("packing", path, "Packing file: granet HDF5, LAMMPS dump or plain text")->required();
  command.add_option("--format", format, "File format: auto, granet, lammps, text")
      ->check(CLI::IsMember({"auto", "granet", "hdf5", "lammps", "text"}))
      ->capture_default_str();
  command.add_option("--frame", frame, "LAMMPS dump frame, 0-based; negative counts from the end")
      ->capture_default_str();
  command.add_option("--state", state, "State of a granet HDF5 series, 0-based; negative counts from the end")
      ->capture_default_str();
  command.add_option("--E", material.youngs_modulus, "Young's modulus of the grains [Pa] (default: file, else 70e9)");
  command.add_option("--nu", material.poisson_ratio, "Poisson's ratio of the grains (default: file, else 0.3)");
  command.add_option("--mu", material.friction, "Friction coefficient (default: file, else 0.3)");
  command.add_option("--density", material.density, "Grain density [kg/m^3] (default: file, else 2500)");
}

void PackingOptions::declare_all_states(CLI::App& command) {
  auto* all = command.add_flag("--all-states", all_states, "Every state of a granet HDF5 series: a CSV table (or --json array)");
  all->excludes(command.get_option("--state"));
}

void PackingOptions::declare_strict(CLI::App& command) {
  command.add_flag("--strict", strict,
                   "Failed physical checks (solid fraction, overlaps, equilibrium) are errors (exit 2), not warnings");
}

std::size_t PackingOptions::count_states() const {
  // Each rank reads for itself; a rank that fails alone takes the others with it (agreed).
  return agreed([&] {
    GRANET_REQUIRE(detect_format(path) == PackingFormat::granet_hdf5,
                   path + ": --all-states needs a granet HDF5 series (this file is " + format_name(detect_format(path)) + ")");
    return count_granet_hdf5_states(path);
  });
}

ReadOptions PackingOptions::read_options() const {
  ReadOptions options;
  try {
    options.format = parse_format_name(format);
  } catch (const InputError& e) {
    throw InputError(std::string("--format: ") + e.what());  // the library names the value, we the flag
  }
  options.frame = frame;
  options.state = state;
  options.material = material;
  options.keep_contacts_of = keep_contacts_of;
  return options;
}

ReadResult PackingOptions::read(const ReadResult* in_memory) const {
  return agreed([&] {
    if (!in_memory) return read_packing(path, read_options());
    GRANET_REQUIRE(!all_states, path + ": --all-states needs a granet HDF5 series, not a packing in memory");
    ReadResult read = *in_memory;
    material.apply(read.packing.material);
    read.packing.material.validate();
    return read;
  });
}

}  // namespace granet::apps
