#include "granet/dynamics/checkpoint.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>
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

PackingState read_checkpoint(const std::string& path) {
  GRANET_REQUIRE(std::filesystem::exists(path), path + ": no checkpoint to resume from");
  return read_granet_hdf5_state(path, -1);
}

void add_engine_options(const std::string& prefix, const EquilibriumCriteria& criteria,
                        const EngineParameters& parameters, OptionNumbers& options) {
  options[prefix + "criterion_force"] = criteria.force;
  options[prefix + "criterion_torque"] = criteria.torque;
  options[prefix + "criterion_stress"] = criteria.stress;
  options[prefix + "criterion_kinetic"] = criteria.kinetic;
  options[prefix + "local_damping"] = parameters.local_damping;
  options[prefix + "normal_damping"] = parameters.normal_damping;
  options[prefix + "tangential_damping"] = parameters.tangential_damping;
  options[prefix + "tangential_unloading_rescale"] = parameters.tangential_unloading_rescale ? 1.0 : 0.0;
  options[prefix + "time_step_fraction"] = parameters.time_step_fraction;
  options[prefix + "skin_fraction"] = parameters.skin_fraction;
  options[prefix + "cell_mass_factor"] = parameters.cell_mass_factor;
  options[prefix + "cell_damping"] = parameters.cell_damping;
}

double checkpoint_number(const PackingState& checkpoint, const std::string& name, const std::string& where,
                         const std::string& command) {
  const auto found = checkpoint.run_numbers.find(name);
  GRANET_REQUIRE(found != checkpoint.run_numbers.end(),
                 where + ": run/" + name + ": missing (not a checkpoint of " + command + ")");
  return found->second;
}

void write_options(const OptionNumbers& options, PackingState& state) {
  for (const auto& [name, value] : options) state.run_numbers[name] = value;
}

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

void require_same_options(const PackingState& checkpoint, const OptionNumbers& options, const std::string& where) {
  for (const auto& [name, value] : options) {
    const auto found = checkpoint.run_numbers.find(name);
    GRANET_REQUIRE(found != checkpoint.run_numbers.end(),
                   where + ": run/" + name + ": missing (the checkpoint is not of this command)");
    // NaN == NaN here: an unset option matches an unset option.
    const bool same = found->second == value || (std::isnan(found->second) && std::isnan(value));
    if (!same) {
      std::ostringstream message;
      message.precision(17);
      message << where << ": run/" << name << " = " << found->second << " in the checkpoint, " << value
              << " in this run: resume with the options of the run that wrote it";
      // The time step's default changed on 24 December 2026 (0.1 to 0.2): name the flag.
      if (ends_with(name, "time_step_fraction")) {
        message.precision(6);
        message << " (--dt-fraction " << found->second << ")";
      }
      throw InputError(message.str());
    }
  }
}

void write_prefixed_report(const EquilibriumReport& report, const std::string& prefix, PackingState& state) {
  PackingState fields;
  write_record(report, fields);
  for (const auto& [name, value] : fields.run_numbers) state.run_numbers[prefix + name] = value;
}

EquilibriumReport read_prefixed_report(const PackingState& state, const std::string& prefix, const std::string& where) {
  PackingState fields;
  for (const auto& [name, value] : state.run_numbers)
    if (name.rfind(prefix, 0) == 0) fields.run_numbers[name.substr(prefix.size())] = value;
  return read_record<EquilibriumReport>(fields, where + " (" + prefix + "*)");
}

ResumedRelaxation resume_relaxation(const std::string& path, const RelaxationOptions& options) {
  const PackingState checkpoint = read_checkpoint(path);
  return {Engine::resume(checkpoint, path), read_record(checkpoint, path, options),
          read_record<RelaxationProgress>(checkpoint, path)};
}

}  // namespace granet::dynamics
