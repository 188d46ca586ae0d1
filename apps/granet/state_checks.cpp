#include "state_checks.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "granet/core/error.hpp"
#include "granet/network/network_part.hpp"
#include "json_output.hpp"

namespace granet::apps {
namespace {

std::string describe(const network::PhysicalCheck& check) {
  if (!std::isfinite(check.limit)) return check.name + ": " + check.advice;
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, " %.4g (limit %.4g)", check.value, check.limit);
  return check.name + numbers + ": " + check.advice;
}

/// The names of the failed checks joined by `separator`; empty when all passed.
std::string failed_names(const std::vector<network::PhysicalCheck>& checks, const char* separator) {
  std::string failed;
  for (const auto& check : checks)
    if (!check.passed) failed += (failed.empty() ? "" : separator) + check.name;
  return failed;
}

}  // namespace

std::string checks_line(const std::vector<network::PhysicalCheck>& checks) {
  const std::string failed = failed_names(checks, ", ");
  return failed.empty() ? "all passed" : "FAILED: " + failed + " (see the warnings)";
}

std::string checks_field(const std::vector<network::PhysicalCheck>& checks) {
  const std::string failed = failed_names(checks, "+");
  return failed.empty() ? "passed" : failed;
}

std::function<std::vector<bool>(const Packing&)> stored_contacts_for(NetworkHeld held) {
  if (held == NetworkHeld::whole) return {};
  return network::stored_contacts_of_part(MPI_COMM_WORLD);
}

CheckedNetwork checked_network(const std::string& path, const ReadResult& read, bool strict, bool warn,
                               NetworkHeld held, network::ContactNetwork* built) {
  CheckedNetwork out;
  try {
    if (built)
      out.network = std::move(*built);
    else
      out.network = held == NetworkHeld::part ? network::build_network_part(MPI_COMM_WORLD, read.packing)
                                              : network::build_contact_network(read.packing);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  out.summary = network::summarize(read.packing, out.network);
  network::StateRecord record;
  record.equilibrium = read.equilibrium;
  const auto force = read.run_numbers.find("criterion_force"), torque = read.run_numbers.find("criterion_torque");
  if (force != read.run_numbers.end()) record.force_criterion = force->second;
  if (torque != read.run_numbers.end()) record.torque_criterion = torque->second;
  out.checks = network::check_physics(read.packing, out.network, out.summary, record);
  std::string failed;
  for (const auto& check : out.checks) {
    if (!check.measured && warn) std::cerr << "note: " << path << ": " << check.name << ": " << check.advice << '\n';
    if (check.passed) continue;
    if (warn) std::cerr << "warning: " << path << ": " << describe(check) << '\n';
    failed += (failed.empty() ? "" : "; ") + describe(check);
  }
  GRANET_REQUIRE(!strict || failed.empty(), path + ": the packing fails its physical checks (--strict): " + failed);
  return out;
}

nlohmann::json checks_json(const std::vector<network::PhysicalCheck>& checks) {
  nlohmann::json list = nlohmann::json::array(), failed = nlohmann::json::array();
  for (const auto& check : checks) {
    list.push_back({{"name", check.name},
                    {"passed", check.passed},
                    {"measured", check.measured},
                    {"value", to_json(check.value)},
                    {"limit", to_json(check.limit)},
                    {"advice", check.advice}});
    if (!check.passed) failed.push_back(check.name);
  }
  return {{"passed", failed.empty()}, {"failed", failed}, {"list", list}};
}

}  // namespace granet::apps
