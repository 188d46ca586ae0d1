#include "granet/dynamics/checkpoint.hpp"

#include <filesystem>
#include <utility>
#include <vector>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/run_record.hpp"

namespace granet::dynamics {

Checkpointer::Checkpointer(CheckpointSchedule schedule, Annotate annotate)
    : schedule_(std::move(schedule)), annotate_(std::move(annotate)) {}

void Checkpointer::attach(Engine& engine) {
  if (!schedule_.active()) return;
  last_step_ = engine.step_count();
  last_time_ = std::chrono::steady_clock::now();
  engine.set_rebuild_hook([this](const Engine& e) { at_rebuild(e); });
}

void Checkpointer::at_rebuild(const Engine& engine) {
  const auto now = std::chrono::steady_clock::now();
  const bool by_steps = schedule_.every_steps > 0 && engine.step_count() - last_step_ >= schedule_.every_steps;
  const bool by_time = schedule_.every_minutes > 0.0 &&
                       std::chrono::duration<double>(now - last_time_).count() >= 60.0 * schedule_.every_minutes;
  if (!by_steps && !by_time) return;
  PackingState state = engine.state();
  if (annotate_) annotate_(state);
  state.label = "checkpoint";
  write_granet_hdf5(schedule_.path, std::vector<PackingState>{state});
  last_step_ = engine.step_count();
  last_time_ = now;
  ++written_;
}

Checkpointer::Annotate relaxation_records(const RelaxationOptions& options, const RelaxationProgress& progress) {
  return [&options, &progress](PackingState& state) {
    write_record(options, state);
    write_record(progress, state);
  };
}

ResumedRelaxation resume_relaxation(const std::string& path, const RelaxationOptions& options) {
  GRANET_REQUIRE(std::filesystem::exists(path), path + ": no checkpoint to resume from");
  const PackingState checkpoint = read_granet_hdf5_state(path, -1);
  return {Engine::resume(checkpoint, path), read_record(checkpoint, path, options),
          read_record<RelaxationProgress>(checkpoint, path)};
}

}  // namespace granet::dynamics
