#pragma once
// Options shared by every command that reads a packing.
#include <string>

#include <CLI/CLI.hpp>

#include "granet/core/packing_io.hpp"

namespace granet::apps {

struct PackingOptions {
  std::string path;
  std::string format = "auto";
  long frame = -1;
  long state = -1;
  MaterialOverride material;

  /// Declares PACKING, --format, --frame, --state, --E, --nu, --mu, --density on `command`.
  void declare(CLI::App& command);
  ReadOptions read_options() const;
};

}  // namespace granet::apps
