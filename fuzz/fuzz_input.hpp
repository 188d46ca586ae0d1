#pragma once
// The readers take a path, not bytes: each input is written to one scratch file of this
// process (under TMPDIR), and the folder is removed when the process ends normally.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace granet::fuzz {

class ScratchInput {
public:
  ScratchInput()
      : folder_(std::filesystem::temp_directory_path() / ("granet-fuzz-" + std::to_string(::getpid()))),
        path_((folder_ / "input").string()) {
    std::filesystem::create_directories(folder_);
  }
  ~ScratchInput() {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }
  ScratchInput(const ScratchInput&) = delete;
  ScratchInput& operator=(const ScratchInput&) = delete;

  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream(path_, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                    static_cast<std::streamsize>(size));
    return path_;
  }

private:
  std::filesystem::path folder_;
  std::string path_;
};

/// The scratch file holding `data`.
inline const std::string& input_file(const std::uint8_t* data, std::size_t size) {
  static ScratchInput scratch;
  return scratch.write(data, size);
}

/// A reader that accepted its input must hold what its callers rely on; a violated
/// expectation is a finding, reported as a crash with the reason.
#define GRANET_FUZZ_EXPECT(cond)                                                        \
  do {                                                                                  \
    if (!(cond)) {                                                                      \
      std::fprintf(stderr, "%s:%d: expectation failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                     \
    }                                                                                   \
  } while (false)

}  // namespace granet::fuzz
