#include "writable_outputs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "granet/core/error.hpp"

namespace granet::apps {
namespace {

void require_writable(const std::string& option, const std::string& path) {
  namespace fs = std::filesystem;
  const std::string where = option + " " + path + ": ";
  std::error_code error;
  GRANET_CHECK_IO(!fs::is_directory(path, error), where + "is a directory");
  fs::path directory = fs::path(path).parent_path();
  if (directory.empty()) directory = ".";
  GRANET_CHECK_IO(fs::exists(directory, error), where + "the directory " + directory.string() + " does not exist");
  GRANET_CHECK_IO(fs::is_directory(directory, error), where + directory.string() + " is not a directory");
  // The write itself goes to a temporary file beside `path` (write_atomically): try one.
  const std::string probe = path + ".probe." + std::to_string(static_cast<long>(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  GRANET_CHECK_IO(fd >= 0, where + "cannot create a file in " + directory.string() + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

void require_writable_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  for (const auto& [option, path] : outputs)
    if (!path.empty()) require_writable(option, path);
}

}  // namespace granet::apps
