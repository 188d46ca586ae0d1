#pragma once
// Test-only failure injection, for the tests of errors that only one MPI rank meets
// (docs/errors.md, "Failures on one rank"). GRANET_TEST_FAIL_RANK=R:POINT makes rank R throw at
// POINT, as if the real failure had happened there; unset (always, outside tests), it does
// nothing. The points and what they throw:
//   read       InputError  (read_packing: the file cannot be read on that rank)
//   factorize  NumericalError (the direct solver's factorization on rank 0)
//   solve      NumericalError (CHOLMOD's solve returns NULL)
//   alloc      std::bad_alloc (the dense eigensolver's matrix on rank 0)
//   rename     IoError     (write_atomically: the rename onto the output fails)
namespace granet {

/// This process's rank in MPI_COMM_WORLD as the injection sees it; set by the program that
/// initialises MPI (0 until then). core/ itself knows nothing of MPI.
void set_test_failure_rank(int rank);

/// Throws the failure of `point` if GRANET_TEST_FAIL_RANK names this rank and this point.
void inject_test_failure(const char* point);

}  // namespace granet
