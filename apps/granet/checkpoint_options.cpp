#include "checkpoint_options.hpp"

namespace granet::apps {

void CheckpointOptions::declare(CLI::App& command) {
  command.add_option("--checkpoint", schedule.path, "Checkpoint file (default: OUT.checkpoint.h5)");
  command.add_option("--checkpoint-every", schedule.every_steps,
                     "Checkpoint every this many steps (0: off), written at the next neighbour rebuild");
  command.add_option("--checkpoint-minutes", schedule.every_minutes, "Checkpoint every this many minutes (0: off)");
  command.add_flag("--resume", resume, "Continue from the checkpoint file (bitwise as if never stopped)");
}

void CheckpointOptions::default_path(const std::string& out) {
  if (schedule.path.empty() && (schedule.every_steps > 0 || schedule.every_minutes > 0.0 || resume))
    schedule.path = out + ".checkpoint.h5";
}

}  // namespace granet::apps
