// Fuzz target: the mode file reader (solvers/mode_file.hpp). An accepted file must hold arrays
// of the sizes its consumers index with; bad input must end in granet::InputError.
#include "fuzz_input.hpp"
#include "granet/core/error.hpp"
#include "granet/solvers/mode_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto m = granet::solvers::read_mode_file(granet::fuzz::input_file(data, size));
    const std::size_t modes = m.n_modes();
    GRANET_FUZZ_EXPECT(m.dofs_per_grain == 3 || m.dofs_per_grain == 6);
    GRANET_FUZZ_EXPECT(m.omega.size() == modes && m.participation.size() == modes &&
                       m.rotational_share.size() == modes);
    GRANET_FUZZ_EXPECT(m.vectors.size() == modes * m.grain_id.size() * static_cast<std::size_t>(m.dofs_per_grain));
  } catch (const granet::InputError&) {
  }
  return 0;
}
