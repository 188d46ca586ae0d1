#pragma once
// The analysis behind `granet moduli` of one stored state: its network and checks, the moduli
// by the stiffness-matrix method, their TI reduction, derived moduli and estimates. Shared by
// `moduli` and `study`, so that both report the same numbers from the same code.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "granet/network/physical_checks.hpp"
#include "granet/network/state_summary.hpp"
#include "granet/solvers/direct_estimates.hpp"
#include "granet/solvers/elastic_analysis.hpp"
#include "granet/solvers/estimates.hpp"
#include "granet/solvers/moduli.hpp"
#include "state_checks.hpp"

namespace granet::apps {

/// The contact law and the solver of an analysis (`moduli --law --kn --solver ...`).
struct AnalysisOptions {
  std::string law = "hertz";
  std::optional<double> linear_normal_stiffness;
  solvers::ModuliOptions moduli;
};

struct Analysis {
  network::StateSummary state;
  solvers::ModuliReport report;
  solvers::TransverseModuli ti;
  solvers::DerivedModuli derived;
  double voigt_bulk = 0;
  solvers::DirectEstimates direct;  ///< the estimates by their definitions
  solvers::ClosedFormEstimates estimates;
  std::vector<network::PhysicalCheck> checks;
};

/// How analyse holds the network: each rank the contacts of its own grains, except for the
/// matrix export, which numbers every contact. Read the packing with stored_contacts_for it.
NetworkHeld network_held(const AnalysisOptions& options);

/// Analyses one state (collective over MPI_COMM_WORLD). `path` names it in messages; `strict`:
/// failed physical checks are bad input; `warn`: print them (rank 0). Sets the contact law of
/// `options.moduli` from `law` and `linear_normal_stiffness`. With `built`, the network part
/// read in parts with `read` (part_read.hpp).
Analysis analyse(const std::string& path, const ReadResult& read, AnalysisOptions& options, bool strict, bool warn,
                 network::ContactNetwork* built = nullptr);

/// The object of `granet moduli --json` (without its "source" and "contact_law").
nlohmann::json to_json(const Analysis& analysis);

/// The contact law and the solver settings a result was computed with (`solver`: the one used,
/// after --solver auto chose).
nlohmann::json law_json(const AnalysisOptions& options, const solvers::ModuliReport& report);

}  // namespace granet::apps
