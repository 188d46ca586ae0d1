#include <unistd.h>

#include <filesystem>

#include "lattice_factory.hpp"

namespace granet::testing {
namespace {

/// This process's scratch folder, made on first use and removed with all it holds when the
/// process ends normally (a crashed test leaves it behind for inspection). One folder per
/// process: each MPI rank and each test binary has its own, so tests run by ctest -j never
/// share files.
class ScratchFolder {
public:
  ScratchFolder() = default;
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  ~ScratchFolder() {
    std::error_code ignored;
    if (!path_.empty()) std::filesystem::remove_all(path_, ignored);
  }
  const std::filesystem::path& path() {
    if (path_.empty()) {
      path_ = std::filesystem::temp_directory_path() / ("granet-tests-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path_);
    }
    return path_;
  }

private:
  std::filesystem::path path_;
};

ScratchFolder& scratch_folder() {
  static ScratchFolder folder;
  return folder;
}

}  // namespace

std::string scratch_path(const std::string& name) { return (scratch_folder().path() / name).string(); }

}  // namespace granet::testing
