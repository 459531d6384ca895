// The message of the InvalidInput an action throws, "" when it throws none: what the tests of bad input compare.
#pragma once

#include <functional>
#include <string>

#include "ikplay/model.hpp"

namespace ikplay {

inline std::string errorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const InvalidInput& error) {
    return error.what();
  }
  return "";
}

}  // namespace ikplay
