#include "text_lines.hpp"

#include <fstream>
#include <sstream>

namespace granet::detail {

TextLines::TextLines(const std::string& path) : path_(path) {
  std::ifstream in(path, std::ios::binary);
  GRANET_REQUIRE(in, path + ": cannot open file for reading");
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines_.push_back(std::move(line));
  }
  GRANET_REQUIRE(!in.bad(), path + ": read error");
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t k = 0;
  while (k < line.size()) {
    while (k < line.size() && (line[k] == ' ' || line[k] == '\t')) ++k;
    const std::size_t start = k;
    while (k < line.size() && line[k] != ' ' && line[k] != '\t') ++k;
    if (k > start) fields.push_back(line.substr(start, k - start));
  }
  return fields;
}

double parse_double(std::string_view field, const std::string& where) {
  double value = 0.0;
  const char* end = field.data() + field.size();
  const char* begin = field.data();
  if (begin != end && *begin == '+') ++begin;  // from_chars rejects a leading '+'
  const auto result = std::from_chars(begin, end, value);
  GRANET_REQUIRE(result.ec == std::errc() && result.ptr == end,
                 where + ": '" + std::string(field) + "' is not a number");
  GRANET_REQUIRE(std::isfinite(value), where + ": '" + std::string(field) + "' is not finite");
  return value;
}

std::int64_t parse_integer(std::string_view field, const std::string& where) {
  std::int64_t value = 0;
  const char* end = field.data() + field.size();
  const char* begin = field.data();
  if (begin != end && *begin == '+') ++begin;
  const auto result = std::from_chars(begin, end, value);
  GRANET_REQUIRE(result.ec == std::errc() && result.ptr == end,
                 where + ": '" + std::string(field) + "' is not an integer");
  return value;
}

}  // namespace granet::detail
