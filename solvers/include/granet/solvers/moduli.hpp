#pragma once
// The whole moduli computation for a packing, behind a Trilinos-free interface: assemble K~,
// L^T, k over the ranks of `comm`, solve, form C (seed eq. 10), optionally export the matrices.
#include <mpi.h>

#include <string>

#include <Eigen/Core>

#include "granet/core/matrix6.hpp"
#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/solvers/solve_report.hpp"

namespace granet::solvers {

struct ModuliOptions {
  network::ContactLawOptions contact_law;
  /// "auto", "direct", "mumps" (direct, factored by MUMPS over every rank), "iterative" (Belos,
  /// any preconditioner) or "multigrid" (block CG with rigid-body MueLu); overrides "Solver" of
  /// the XML file; empty: the file's, else auto.
  std::string method = "auto";
  std::string parameter_file;     ///< Teuchos XML ParameterList merged over the defaults
  std::string export_directory;   ///< if set, write G, Kloc, K (MatrixMarket) there
};

struct ModuliReport {
  Matrix6 moduli = Matrix6::Zero();  ///< C [Pa]
  Matrix6 voigt = Matrix6::Zero();   ///< k / Omega
  double symmetry_error = 0.0;
  SolveReport solve;
  std::string solver_choice;  ///< the solver used: direct, iterative or multigrid
  std::string solver_reason;  ///< why (auto's memory estimate, or "requested")
  int ranks = 1;
  double assembly_seconds = 0.0;
  double total_seconds = 0.0;
  std::size_t n_nodes = 0;            ///< backbone grains
  std::size_t n_dofs = 0;             ///< unknowns of K~
  std::size_t n_contacts = 0;         ///< backbone contacts
  std::size_t n_two_coordinated = 0;  ///< floppy grains (one zero mode each)
  double mean_normal_stiffness = 0.0;  ///< <K_N> of the law used [N/m]
  double mean_contact_diameter = 0.0;  ///< <d> over backbone contacts [m]
};

/// Collective over `comm`. Throws InputError (bad parameters) or NumericalError (a solve whose
/// residual fails its check).
ModuliReport compute_moduli(MPI_Comm comm, const Packing& packing, const network::ContactNetwork& network,
                            const ModuliOptions& options);

}  // namespace granet::solvers
