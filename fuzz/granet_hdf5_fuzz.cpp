// Fuzz target: the granet HDF5 reader: one state through read_packing (as the commands read
// it), then the whole series. Bad input must end in granet::InputError; anything else is a
// finding.
#include "fuzz_input.hpp"
#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "packing_expectations.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = granet::fuzz::input_file(data, size);
  granet::ReadOptions options;
  options.format = granet::PackingFormat::granet_hdf5;
  try {
    granet::fuzz::expect_valid_packing(granet::read_packing(path, options).packing);
  } catch (const granet::InputError&) {
  }
  try {
    const auto states = granet::read_granet_hdf5(path);
    GRANET_FUZZ_EXPECT(states.size() == granet::count_granet_hdf5_states(path));
  } catch (const granet::InputError&) {
  }
  return 0;
}
