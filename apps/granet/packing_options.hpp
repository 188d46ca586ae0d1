#pragma once
// Options shared by every command that reads a packing.
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "granet/core/packing_io.hpp"

namespace granet::apps {

struct PackingOptions {
  std::string path;
  std::string format = "auto";
  long frame = -1;
  long state = -1;
  MaterialOverride material;
  bool all_states = false;
  bool strict = false;
  /// ReadOptions::keep_contacts_of for the command's reads (all stored contacts if empty).
  std::function<std::vector<bool>(const Packing&)> keep_contacts_of;

  /// Declares PACKING, --format, --frame, --state, --E, --nu, --mu, --density on `command`.
  void declare(CLI::App& command);
  /// Declares --all-states (commands that tabulate a granet HDF5 series).
  void declare_all_states(CLI::App& command);
  /// Declares --strict (commands that check the packing's physics: info, moduli, modes, floppy).
  void declare_strict(CLI::App& command);
  /// With --all-states: the number of states of the file (a granet HDF5 series, else an error).
  std::size_t count_states() const;
  ReadOptions read_options() const;
  /// The packing the command works on: `in_memory` (a packing given by a caller such as the
  /// Python module, the material options applied over its material) if given, else the file.
  ReadResult read(const ReadResult* in_memory = nullptr) const;
};

}  // namespace granet::apps
