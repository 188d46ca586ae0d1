// Fuzz target: the plain text packing reader, through read_packing (validation and wrapping
// included). Bad input must end in granet::InputError; anything else is a finding.
#include "fuzz_input.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "packing_expectations.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  granet::ReadOptions options;
  options.format = granet::PackingFormat::plain_text;
  try {
    granet::fuzz::expect_valid_packing(granet::read_packing(granet::fuzz::input_file(data, size), options).packing);
  } catch (const granet::InputError&) {
  }
  return 0;
}
