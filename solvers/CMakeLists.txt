# granet::solvers — moduli by the Schur complement, linear solvers (CHOLMOD, MUMPS, Amesos2, Belos with
# Ifpack2 or MueLu), estimates, eigenmodes and the mode file. Trilinos appears only in the .cpp files and in
# linear_solver.hpp / schur_complement.hpp (forward declarations and ParameterList).
find_package(LAPACK REQUIRED)
granet_add_module(NAME solvers
  SOURCES
    src/trilinos_session.cpp
    src/linear_solver.cpp
    src/direct_solver.cpp
    src/cholmod_factorization.cpp
    src/mumps_factorization.cpp
    src/amesos2_factorization.cpp
    src/iterative_solver.cpp
    src/muelu_preconditioner.cpp
    src/grain_rows.cpp
    src/structural_reduction.cpp
    src/block_scaling.cpp
    src/rigid_body_modes.cpp
    src/multigrid_solver.cpp
    src/solver_choice.cpp
    src/schur_complement.cpp
    src/moduli.cpp
    src/elastic_analysis.cpp
    src/estimates.cpp
    src/direct_estimates.cpp
    src/root_gather.cpp
    src/dense_eigensolver.cpp
    src/anasazi_eigensolver.cpp
    src/preconditioned_lobpcg.cpp
    src/mode_metrics.cpp
    src/structural_projection.cpp
    src/dense_modes.cpp
    src/krylov_mode_search.cpp
    src/vibration_modes.cpp
    src/kpm_density.cpp
    src/floppy_modes.cpp
    src/network_modes.cpp
    src/mode_file.cpp
  PUBLIC_DEPS granet::network MPI::MPI_CXX
  PRIVATE_DEPS granet::trilinos granet::cholmod granet::mumps LAPACK::LAPACK $<BUILD_INTERFACE:granet_core_hdf5>)
