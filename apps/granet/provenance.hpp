#pragma once
// What produced a result, carried in every report so that a saved JSON says where it came
// from: the file and the state or frame read, the material with the source of each value
// (file, option or default), and granet's version.
#include <string>

#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "packing_options.hpp"

namespace granet::apps {

nlohmann::json provenance_json(const PackingOptions& options, const ReadResult& read);

/// The same on one line, for the human reports.
std::string provenance_line(const PackingOptions& options, const ReadResult& read);

}  // namespace granet::apps
