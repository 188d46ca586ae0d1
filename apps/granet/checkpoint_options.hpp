#pragma once
// The checkpoint options of the long DEM commands (relax, prepare, compress): --checkpoint,
// --checkpoint-every, --checkpoint-minutes and --resume, the same on each.
#include <string>

#include <CLI/CLI.hpp>

#include "granet/dynamics/checkpoint.hpp"

namespace granet::apps {

struct CheckpointOptions {
  dynamics::CheckpointSchedule schedule;
  bool resume = false;
  void declare(CLI::App& command);
  /// OUT.checkpoint.h5 when checkpoints or a resume are asked for without --checkpoint.
  void default_path(const std::string& out);
  dynamics::ProtocolCheckpoints protocol() const { return {schedule, resume}; }
};

}  // namespace granet::apps
