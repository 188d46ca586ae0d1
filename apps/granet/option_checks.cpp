#include "option_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <string>

namespace granet::apps {

CLI::Validator positive_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const long long value = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || value < 1) return "must be a positive integer, got " + text;
        return "";
      },
      "POSITIVE", "positive integer");
}

CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(value) || !(value > 0.0))
          return "must be a positive number, got " + text;
        return "";
      },
      "POSITIVE", "positive number");
}

}  // namespace granet::apps
