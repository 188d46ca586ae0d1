#pragma once
// Line-oriented reading for the text formats, with the file and line in every error.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "granet/core/error.hpp"

namespace granet::detail {

/// A whole text file split into lines; line numbers are 1-based.
class TextLines {
public:
  explicit TextLines(const std::string& path);
  const std::string& path() const { return path_; }
  std::size_t size() const { return lines_.size(); }
  const std::string& line(std::size_t index) const { return lines_[index]; }
  /// "file:line: field"
  std::string where(std::size_t index, const std::string& field = "") const {
    return located(path_, static_cast<long>(index + 1), field);
  }

private:
  std::string path_;
  std::vector<std::string> lines_;
};

/// Grain ids seen so far with the line of each: a repeated id is an error naming both lines.
class IdLines {
public:
  /// Throws InputError "file:line: id: duplicate id N (first on line M)" for a repeated id.
  void add(std::int64_t id, const TextLines& text, std::size_t index) {
    const auto [it, inserted] = first_.emplace(id, index);
    GRANET_REQUIRE(inserted, text.where(index, "id") + ": duplicate id " + std::to_string(id) + " (first on line " +
                                 std::to_string(it->second + 1) + ")");
  }

private:
  std::unordered_map<std::int64_t, std::size_t> first_;
};

/// Whitespace-separated fields of a line.
std::vector<std::string_view> split_fields(std::string_view line);

/// Strict number parsing: the whole field must be a finite number.
double parse_double(std::string_view field, const std::string& where);
std::int64_t parse_integer(std::string_view field, const std::string& where);

inline bool is_blank_or_comment(std::string_view line) {
  for (char c : line) {
    if (c == '#') return true;
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

}  // namespace granet::detail
