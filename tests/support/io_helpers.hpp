#pragma once
// Small helpers for reader tests: scratch files and error-message checks.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include "granet/core/error.hpp"
#include "lattice_factory.hpp"

namespace granet::testing {

/// Writes `content` to a fresh scratch file and returns its path.
inline std::string text_file(const std::string& name, const std::string& content) {
  const std::string path = scratch_path(name);
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

/// Runs `read` and checks it throws InputError whose message contains every fragment.
inline void expect_input_error(const std::function<void()>& read, std::initializer_list<std::string> fragments) {
  try {
    read();
    ADD_FAILURE() << "expected granet::InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const auto& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << "message '" << message << "' lacks '" << fragment << "'";
    }
  }
}

}  // namespace granet::testing
