#pragma once
// The floppy-mode report of a contact network: zero modes by kind, the mechanisms (zero modes
// not explained grain by grain) with the grains they move, and the degree of hyperstaticity.
#include <cstddef>
#include <string>
#include <vector>

#include "granet/solvers/vibration_modes.hpp"

namespace granet::solvers {

struct Mechanism {
  std::vector<std::size_t> grains;  ///< packing indices of the grains it moves, ascending
  std::size_t dimension = 0;        ///< zero modes living on these grains
};

struct FloppyReport {
  std::string springs;           ///< "backbone" or "all"
  bool frictionless = false;
  std::size_t zero_modes = 0;    ///< every zero mode, the springless grains' included
  std::size_t translations = 0;
  /// Grains: without a spring (rattlers for backbone springs, isolated grains for all springs),
  /// with one spring contact, with two.
  std::size_t springless = 0, one_contact = 0, two_contact = 0;
  std::size_t springless_modes = 0, one_contact_modes = 0, two_contact_modes = 0, other_local_modes = 0;
  std::size_t mechanisms = 0;    ///< zero modes beyond the structural ones
  std::vector<Mechanism> mechanism_clusters;
  std::vector<std::size_t> springless_grains, one_contact_grains, two_contact_grains, other_local_grains;
  std::size_t network_grains = 0;   ///< N': grains of A
  std::size_t contacts = 0;         ///< N_c: spring contacts
  std::size_t constraints = 0;      ///< rows of G
  std::size_t unknowns = 0;         ///< columns of G over the grains
  long long hyperstaticity = 0;     ///< h = constraints - unknowns + zero modes of A
  double coordination = 0.0;        ///< z* = 2 N_c / N'
  double isostatic_coordination = 0.0;  ///< 4 frictional, 6 frictionless
  bool kernel_complete = false;
  std::string method;
  std::string method_reason;  ///< ModeSpectrum::method_reason
};

/// `spectrum` from compute_modes() (its zero-mode count and mechanism vectors). Not collective:
/// compute_modes() has already broadcast the mechanism vectors, so every rank finds the same
/// clusters from its own copy, with no communication.
FloppyReport floppy_report(const Packing& packing, const network::VibrationSystem& system,
                           const network::StructuralKernel& kernel, const ModeSpectrum& spectrum);

}  // namespace granet::solvers
