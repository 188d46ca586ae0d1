#pragma once
// Checkpoints of a long DEM run and the resume from them. A checkpoint is written right after a
// neighbour rebuild (the engine's rebuild hook), where `Engine::state()` is a state from which
// `Engine::resume` continues bitwise, at the first rebuild a given number of steps or minutes
// after the last one; it carries whatever the caller's loop needs besides the engine (for
// `relax`, its options and progress), so that a resumed run stops at the same step.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "granet/core/packing.hpp"
#include "granet/dynamics/engine.hpp"
#include "granet/dynamics/relaxation.hpp"

namespace granet::dynamics {

struct CheckpointSchedule {
  std::string path;              ///< the checkpoint file, overwritten at each checkpoint
  std::int64_t every_steps = 0;  ///< steps between checkpoints; 0: not by steps
  double every_minutes = 0.0;    ///< wall-clock minutes between checkpoints; 0: not by time
  bool active() const { return !path.empty() && (every_steps > 0 || every_minutes > 0.0); }
};

class Checkpointer {
public:
  /// Adds the caller's records to each checkpoint before it is written.
  using Annotate = std::function<void(PackingState&)>;
  Checkpointer(CheckpointSchedule schedule, Annotate annotate = {});
  Checkpointer(const Checkpointer&) = delete;  // the engine's hook points at it
  Checkpointer& operator=(const Checkpointer&) = delete;

  /// Makes the schedule `engine`'s rebuild hook (nothing if it is inactive), counting from the
  /// engine's current step and from now. The checkpointer must outlive the engine's runs.
  void attach(Engine& engine);
  std::size_t written() const { return written_; }

private:
  void at_rebuild(const Engine& engine);

  CheckpointSchedule schedule_;
  Annotate annotate_;
  std::int64_t last_step_ = 0;
  std::chrono::steady_clock::time_point last_time_;
  std::size_t written_ = 0;
};

/// What a checkpoint of `relax` carries besides the engine: `options` and `progress` as they
/// are when it is written (read through the references; both must outlive the checkpointer).
Checkpointer::Annotate relaxation_records(const RelaxationOptions& options, const RelaxationProgress& progress);

/// A relaxation taken up from the last state of a checkpoint file.
struct ResumedRelaxation {
  Engine engine;
  RelaxationOptions options;  ///< as stored, with the step limit of `options` given to resume
  RelaxationProgress progress;
};
ResumedRelaxation resume_relaxation(const std::string& path, const RelaxationOptions& options);

/// Checkpoints of a long protocol (prepare, compress), and where to resume from.
struct ProtocolCheckpoints {
  CheckpointSchedule schedule;  ///< inactive: none written
  /// Continue from the last checkpoint in `schedule.path`, which a run with the same options
  /// wrote; the run then ends bitwise where the uninterrupted one ends.
  bool resume = false;
};

/// The options a resumed protocol (prepare, compress) must share with the run that wrote its
/// checkpoint, as named numbers (run/NAME attributes of the checkpoint).
using OptionNumbers = std::map<std::string, double>;
/// The criteria and the engine parameters a protocol takes from its caller, under `prefix`
/// (the strain-rate cap and reference stress, which the protocol sets, and the thread count,
/// which the checkpoint's engine keeps, are left out).
void add_engine_options(const std::string& prefix, const EquilibriumCriteria& criteria,
                        const EngineParameters& parameters, OptionNumbers& options);
void write_options(const OptionNumbers& options, PackingState& state);
/// A protocol's record in a checkpoint; InputError naming it (and `command`) when absent.
double checkpoint_number(const PackingState& checkpoint, const std::string& name, const std::string& where,
                         const std::string& command);
/// Throws InputError naming the first option whose value differs from the checkpoint's (or
/// that the checkpoint lacks), so that a run resumed with other options does not silently mix
/// two protocols.
void require_same_options(const PackingState& checkpoint, const OptionNumbers& options, const std::string& where);
/// Every stored field of an EquilibriumReport, under `prefix` (protocols keep one per stage).
void write_prefixed_report(const EquilibriumReport& report, const std::string& prefix, PackingState& state);
EquilibriumReport read_prefixed_report(const PackingState& state, const std::string& prefix, const std::string& where);
/// The last state of a checkpoint file, checked to be one.
PackingState read_checkpoint(const std::string& path);

}  // namespace granet::dynamics
