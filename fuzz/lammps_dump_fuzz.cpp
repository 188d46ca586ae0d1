// Fuzz target: the LAMMPS dump reader, through read_packing, on the last and the first frame.
// Bad input must end in granet::InputError; anything else is a finding.
#include "fuzz_input.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "packing_expectations.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = granet::fuzz::input_file(data, size);
  granet::ReadOptions options;
  options.format = granet::PackingFormat::lammps_dump;
  for (const long frame : {-1L, 0L}) {
    options.frame = frame;
    try {
      granet::fuzz::expect_valid_packing(granet::read_packing(path, options).packing);
    } catch (const granet::InputError&) {
    }
  }
  return 0;
}
