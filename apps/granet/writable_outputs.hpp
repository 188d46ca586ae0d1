#pragma once
// Before a long command starts (relax, prepare, compress, modes --modes), every output it will
// write must be writable, so that hours of work are not lost at the last step (docs/errors.md).
#include <string>
#include <utility>
#include <vector>

namespace granet::apps {

/// Each (option, path) with a non-empty path: the path is not a directory, its directory exists
/// and a file can be created there (tried: a probe file is created and removed, which also
/// catches read-only file systems and a root user's access). Throws IoError naming the path.
void require_writable_outputs(const std::vector<std::pair<std::string, std::string>>& outputs);

}  // namespace granet::apps
