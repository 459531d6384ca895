// The one JSON reader: parsing with the nesting cap and duplicate keys refused, typed values, objects with fixed keys.
#include "ikplay/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <utility>
#include <vector>

#include "ikplay/limits.hpp"

namespace ikplay::json {
namespace {

constexpr const char* kRangeProblem = "must be finite and at most 1e9 in magnitude";

// "line 3, column 13" of byte `byte` (1-based, as nlohmann counts; one past the end for an unexpected end of input).
std::string position(const std::string& text, size_t byte) {
  const size_t end = std::min(byte, text.size());
  const size_t line = 1 + std::count(text.begin(), text.begin() + end, '\n');
  const size_t lineStart = end == 0 ? std::string::npos : text.rfind('\n', end - 1);
  const size_t column = lineStart == std::string::npos ? byte : byte - lineStart - 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Before parsing: nlohmann's parser does not recurse, but the tree it builds would be dumped and copied recursively.
void checkNesting(const std::string& text, const std::string& name) {
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;  // the escaped character cannot end the string
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxNesting) {
        fail(name, "invalid JSON at " + position(text, i + 1) + ": nested deeper than " + std::to_string(kMaxNesting) +
                       " levels");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

// Builds the tree as the builder Json::parse itself uses does (detail::json_sax_dom_parser), except that an object
// grows without copying its members: ordered_json's members are pairs with a const key, so its vector copies them,
// values and all, when it grows, then destroys the old ones, and destroying a non-empty value allocates (dismantle):
// on a full heap that was std::terminate. Here the keys are copied first and then the values moved (noexcept).
class DomBuilder {
 public:
  explicit DomBuilder(Json& root) : root_(root) {}

  template <typename Value>
  bool value(Value&& v) {
    add(std::forward<Value>(v));
    return true;
  }
  bool start(Json::value_t container) {
    stack_.push_back(add(container));
    return true;
  }
  bool key(const std::string& key) {
    Json::object_t& members = stack_.back()->get_ref<Json::object_t&>();
    if (members.size() == members.capacity()) grow(members);
    members.emplace_back(key, nullptr);  // no reallocation: there is room
    member_ = &members.back().second;
    return true;
  }
  bool end() {
    stack_.pop_back();
    return true;
  }

 private:
  template <typename Value>
  Json* add(Value&& v) {
    if (stack_.empty()) {
      root_ = Json(std::forward<Value>(v));
      return &root_;
    }
    if (stack_.back()->is_array()) {
      Json::array_t& elements = stack_.back()->get_ref<Json::array_t&>();
      elements.emplace_back(std::forward<Value>(v));  // a growing array moves its elements (noexcept)
      return &elements.back();
    }
    *member_ = Json(std::forward<Value>(v));
    return member_;
  }
  static void grow(Json::object_t& members) {
    Json::object_t grown;
    grown.reserve(std::max<size_t>(4, 2 * members.size()));
    for (const auto& member : members) grown.emplace_back(member.first, nullptr);  // may throw: nothing moved yet
    auto to = grown.begin();
    for (auto& member : members) (to++)->second = std::move(member.second);
    members.swap(grown);  // the old pairs, their values moved out, go with `grown`
  }

  Json& root_;
  std::vector<Json*> stack_;  // the containers being read, innermost last
  Json* member_ = nullptr;    // the value of the object's member being read
};

// Builds the tree with DomBuilder (parse's callback form was 17 times slower on a 100,000-link scene), keeping the
// path of the value being read: a repeated key is refused where it stands (nlohmann would keep the last silently), a
// number too large for a double (which nlohmann refuses while parsing) is reported at its field like any other bad
// number, and a syntax error by its line and column.
class TrackingParser : public nlohmann::json_sax<Json> {
 public:
  TrackingParser(const std::string& text, const std::string& name, const std::string& root, Json& result)
      : text_(text), name_(name), root_(root), dom_(result) {}

  bool null() override { return valueRead() && dom_.value(nullptr); }
  bool boolean(bool value) override { return valueRead() && dom_.value(value); }
  bool number_integer(number_integer_t value) override { return valueRead() && dom_.value(value); }
  bool number_unsigned(number_unsigned_t value) override { return valueRead() && dom_.value(value); }
  bool number_float(number_float_t value, const string_t&) override { return valueRead() && dom_.value(value); }
  bool string(string_t& value) override { return valueRead() && dom_.value(value); }
  bool binary(binary_t& value) override { return valueRead() && dom_.value(std::move(value)); }
  bool start_object(std::size_t) override {
    levels_.push_back({false, 0, "", {}});
    return dom_.start(Json::value_t::object);
  }
  bool key(string_t& key) override {
    Level& level = levels_.back();
    level.key = key;
    if (!level.keys.insert(key).second) fail(path(), "duplicate key");
    return dom_.key(key);
  }
  bool end_object() override {
    levels_.pop_back();
    return valueRead() && dom_.end();
  }
  bool start_array(std::size_t) override {
    levels_.push_back({true, 0, "", {}});
    return dom_.start(Json::value_t::array);
  }
  bool end_array() override {
    levels_.pop_back();
    return valueRead() && dom_.end();
  }
  bool parse_error(std::size_t byte, const std::string&, const Json::exception& error) override {
    if (error.id == 406) fail(path(), kRangeProblem);  // number overflow: the only range error a parse raises
    // nlohmann's message repeats its own position ("... at line 1, column 6: detail"); keep the detail.
    const std::string message = error.what();
    const size_t column = message.find("column ");
    const size_t colon = message.find(": ", column == std::string::npos ? 0 : column);
    fail(name_, "invalid JSON at " + position(text_, byte) + ": " +
                    (colon == std::string::npos ? message : message.substr(colon + 2)));
  }

 private:
  struct Level {
    bool array;
    size_t index;  // of the element being read
    std::string key;
    std::unordered_set<std::string> keys;
  };

  // Counts the value in its array; the next one there has the next index. Always true (the parse goes on).
  bool valueRead() {
    if (!levels_.empty() && levels_.back().array) ++levels_.back().index;
    return true;
  }

  // The path of the value being read: before a value is complete its array index has not been counted yet.
  std::string path() const {
    std::string result = root_;
    for (const Level& level : levels_) result = level.array ? element(result, level.index) : member(result, level.key);
    return result.empty() ? name_ : result;
  }

  const std::string& text_;
  const std::string& name_;
  const std::string& root_;
  DomBuilder dom_;
  std::vector<Level> levels_;
};

}  // namespace

Json parseJson(const std::string& text, const std::string& name, const std::string& root) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) fail(name, "empty document");
  if (text.size() > kMaxDocumentBytes) {
    fail(name, "the document is " + std::to_string(text.size()) + " bytes, more than the " +
                   std::to_string(kMaxDocumentBytes >> 20) + " MiB one document may hold");
  }
  checkNesting(text, name);
  Json result;
  try {
    TrackingParser parser(text, name, root, result);
    Json::sax_parse(text, &parser);
  } catch (...) {
    dismantle(result);  // what was read before the error (dismantle says why)
    throw;
  }
  return result;
}

void dismantle(Json& value) noexcept {
  if (value.is_array()) {
    Json::array_t& elements = value.get_ref<Json::array_t&>();
    for (Json& element : elements) dismantle(element);
    elements.clear();  // leaves and empty containers: their destructors allocate nothing
  } else if (value.is_object()) {
    Json::object_t& members = value.get_ref<Json::object_t&>();
    for (auto& member : members) dismantle(member.second);
    members.clear();
  }
}

void fail(const std::string& path, const std::string& problem) { throw InvalidInput(path + ": " + problem); }

std::string member(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::string element(const std::string& path, size_t index) { return path + "[" + std::to_string(index) + "]"; }

std::string describe(const Json& value) {
  if (value.is_array())
    return "array of " + std::to_string(value.size()) + (value.size() == 1 ? " element" : " elements");
  if (value.is_object()) return "object";
  if (value.is_string()) {
    constexpr size_t kLongest = 40;
    const std::string& text = value.get_ref<const std::string&>();
    // Replacing invalid UTF-8 also mends a character cut in two by the shortening.
    const Json shown = text.size() <= kLongest ? text : text.substr(0, kLongest - 3) + "...";
    return shown.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
  return value.dump();
}

void failUnknown(const std::string& path, const std::string& what, const std::string& name,
                 const std::string& allowed) {
  fail(path, "unknown " + what + " " + describe(name) + " (allowed: " + allowed + ")");
}

double readNumber(const Json& value, const std::string& path) {
  if (!value.is_number()) fail(path, "must be a number, got " + describe(value));
  const double number = value.get<double>();
  if (!std::isfinite(number) || std::abs(number) > kMaxMagnitude) fail(path, kRangeProblem);
  return number;
}

std::vector<double> readNumbers(const Json& value, const std::string& path) {
  if (!value.is_array()) fail(path, "must be an array of numbers, got " + describe(value));
  std::vector<double> numbers;
  numbers.reserve(value.size());
  for (size_t i = 0; i < value.size(); ++i) numbers.push_back(readNumber(value[i], element(path, i)));
  return numbers;
}

std::vector<double> readNumbers(const Json& value, const std::string& path, size_t count) {
  if (!value.is_array() || value.size() != count) {
    fail(path, "must be an array of " + std::to_string(count) + " numbers, got " + describe(value));
  }
  return readNumbers(value, path);
}

glm::dvec3 readVec3(const Json& value, const std::string& path) {
  const std::vector<double> v = readNumbers(value, path, 3);
  return {v[0], v[1], v[2]};
}

double readWholeNumber(const Json& value, const std::string& path) {
  constexpr double kLargestExact = 9007199254740992.0;  // 2^53
  if (!value.is_number()) fail(path, "must be an integer, got " + describe(value));
  const double number = value.get<double>();
  if (number != std::floor(number)) fail(path, "must be an integer, got " + describe(value));
  if (std::abs(number) > kLargestExact)
    fail(path, "must be an integer of at most 2^53 in magnitude, got " + describe(value));
  return number;
}

bool readBool(const Json& value, const std::string& path) {
  if (!value.is_boolean()) fail(path, "must be true or false, got " + describe(value));
  return value.get<bool>();
}

std::string readString(const Json& value, const std::string& path) {
  if (!value.is_string()) fail(path, "must be a string, got " + describe(value));
  return value.get<std::string>();
}

std::string readNonEmptyString(const Json& value, const std::string& path) {
  if (!value.is_string() || value.get_ref<const std::string&>().empty()) {
    fail(path, "must be a non-empty string, got " + describe(value));
  }
  return value.get<std::string>();
}

const Json& readArray(const Json& value, const std::string& path) {
  if (!value.is_array()) fail(path, "must be an array, got " + describe(value));
  return value;
}

const Json& readArray(const Json& value, const std::string& path, size_t most, const char* what) {
  readArray(value, path);
  if (value.size() > most) {
    fail(path, "at most " + std::to_string(most) + " " + what + ", got " + std::to_string(value.size()));
  }
  return value;
}

std::string readChoice(const Json& value, const std::string& path, const std::string& allowed) {
  if (!value.is_string()) fail(path, "must be a string (one of " + allowed + "), got " + describe(value));
  return value.get<std::string>();
}

JsonObject::JsonObject(const Json& value, const std::string& path, const std::vector<const char*>& allowed,
                       const std::string& name)
    : value_(value), path_(path), name_(name.empty() ? path : name) {
  if (!value.is_object()) fail(name_, "must be an object, got " + describe(value));
  for (const auto& entry : value.items()) {
    const auto known = [&](const char* key) { return entry.key() == key; };
    if (std::any_of(allowed.begin(), allowed.end(), known)) continue;
    std::string list;
    for (const char* key : allowed) list += (list.empty() ? "" : ", ") + std::string(key);
    fail(member(path, entry.key()), "unknown key (allowed: " + list + ")");
  }
}

const Json* JsonObject::find(const char* key) const {
  const auto found = value_.find(key);
  return found == value_.end() ? nullptr : &*found;
}

const Json& JsonObject::require(const char* key, const std::string& expected) const {
  const Json* found = find(key);
  if (!found) fail(path(key), "missing (must be " + expected + ")");
  return *found;
}

}  // namespace ikplay::json
