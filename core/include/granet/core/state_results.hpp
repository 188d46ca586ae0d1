#pragma once
// Results stored with the states of a granet HDF5 series (docs/hdf5_schema.md, results/): one
// named set per computation (e.g. "moduli_hertz"), of numbers, texts and 6x6 matrices.
#include <cstddef>
#include <map>
#include <string>

#include "granet/core/matrix6.hpp"

namespace granet {

struct StateResults {
  std::map<std::string, double> numbers;       ///< attributes of results/<name>
  std::map<std::string, std::string> texts;    ///< attributes of results/<name>
  std::map<std::string, Matrix6> matrices;     ///< (6,6) datasets in results/<name>
};

/// Replaces the sets `results` (by name) of state `index` of the granet file `path`; other
/// sets are kept. Atomic: a copy of the file is updated and renamed over it, so a run killed
/// meanwhile leaves the file as it was.
void write_state_results(const std::string& path, std::size_t index, const std::map<std::string, StateResults>& results);

/// Every set of results/ of state `index`, by name (empty when none was written).
std::map<std::string, StateResults> read_state_results(const std::string& path, std::size_t index);

}  // namespace granet
