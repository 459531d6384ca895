// Numbers in messages and reasons: short, and the same everywhere ("0.435", "1e-06", "1e+09").
#pragma once

#include <cstdio>
#include <string>

namespace ikplay {

inline std::string numberText(double value, int digits = 4) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, value);
  return text;
}

}  // namespace ikplay
