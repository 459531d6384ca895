// Typed JSON field readers with field-path errors.
#include "ikplay/json_fields.hpp"

#include <algorithm>
#include <cmath>

namespace ikplay {

namespace {

// nlohmann's dump, copy and destruction recurse once per nesting level, so a hostile document could overflow the
// stack (wasm's above all); no section we read nests more than a few levels.
constexpr int kMaxNesting = 256;

int nestingDepth(const std::string& text) {
  int depth = 0;
  int deepest = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

}  // namespace

Json parseJsonText(const std::string& text, const std::string& path) {
  if (nestingDepth(text) > kMaxNesting)
    failField(path, "nested deeper than " + std::to_string(kMaxNesting) + " levels");
  try {
    return Json::parse(text);
  } catch (const Json::exception& error) {
    failField(path, std::string("invalid JSON: ") + error.what());
  }
}

void failField(const std::string& path, const std::string& problem) { throw InvalidInput(path + ": " + problem); }

std::string fieldMember(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string fieldElement(const std::string& path, size_t index) { return path + "[" + std::to_string(index) + "]"; }

const Json& requireObject(const Json& value, const std::string& path) {
  if (!value.is_object()) failField(path, std::string("must be an object, not ") + value.type_name());
  return value;
}

const Json& requireArray(const Json& value, const std::string& path) {
  if (!value.is_array()) failField(path, std::string("must be an array, not ") + value.type_name());
  return value;
}

double readNumber(const Json& value, const std::string& path) {
  if (!value.is_number()) failField(path, std::string("must be a number, not ") + value.type_name());
  const double number = value.get<double>();
  if (!std::isfinite(number) || std::abs(number) > kMaxMagnitude) {
    failField(path, "must be finite and at most 1e9 in magnitude");
  }
  return number;
}

std::vector<double> readNumbers(const Json& value, const std::string& path) {
  requireArray(value, path);
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) numbers.push_back(readNumber(value[i], fieldElement(path, i)));
  return numbers;
}

glm::dvec3 readVec3(const Json& value, const std::string& path) {
  const std::vector<double> numbers = readNumbers(value, path);
  if (numbers.size() != 3) failField(path, "must hold 3 numbers, not " + std::to_string(numbers.size()));
  return {numbers[0], numbers[1], numbers[2]};
}

int readInteger(const Json& value, const std::string& path) {
  const double number = readNumber(value, path);
  if (number != std::floor(number) || std::abs(number) > 2147483647.0) failField(path, "must be an integer");
  return static_cast<int>(number);
}

bool readBool(const Json& value, const std::string& path) {
  if (!value.is_boolean()) failField(path, std::string("must be true or false, not ") + value.type_name());
  return value.get<bool>();
}

std::string readString(const Json& value, const std::string& path) {
  if (!value.is_string()) failField(path, std::string("must be a string, not ") + value.type_name());
  return value.get<std::string>();
}

void rejectUnknownKeys(const Json& object, const std::string& path, const std::vector<std::string>& allowed) {
  for (const auto& item : object.items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end()) {
      failField(fieldMember(path, item.key()), "unknown key");
    }
  }
}

}  // namespace ikplay
