// The one JSON reader of every input: scenes (links, dh, effectors, root), their targets and solver sections and
// benchmark sets are parsed and read through these functions, so that every error reads "<field path>: <problem>",
// e.g. "links[3].joint.axis: must be a non-zero 3-vector" or "solver.damping: must be a number, got \"x\"".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ikplay/enum_names.hpp"
#include "ikplay/model.hpp"

namespace ikplay::json {

// Ordered, so unknown keys are reported in document order and sections kept as text keep their key order.
using Json = nlohmann::ordered_json;

// Far deeper than any input nests (a benchmark set's scene: 6 levels), yet shallow enough for nlohmann's dump and
// copy, which recurse once per level: a pasted document nested 100,000 deep would otherwise overflow the stack
// (WebAssembly's is small).
constexpr int kMaxNesting = 64;

// Parses the text of the document `name` ("scene", "set", "targets"), whose fields' paths start at `root`: "" for a
// scene or a set (their keys are named bare, "links[0]"), the section's key for a section on its own ("targets").
// Throws InvalidInput: "<name>: empty document", "<name>: invalid JSON at line 3, column 13: <what>", the same with
// "nested deeper than 64 levels", "<path>.<key>: duplicate key" and, for a number too large for a double, "<path>:
// must be finite and at most 1e9 in magnitude" like any other out-of-range number.
Json parseJson(const std::string& text, const std::string& name, const std::string& root = "");

// Empties `value` from its leaves up without allocating, so that its destructor has nothing left to move: nlohmann's
// destructor of a non-empty array or object moves the children to a std::vector (so that deep documents do not
// recurse), which allocates, and is noexcept, so on a full heap it ended in std::terminate (issue 12). Recurses as
// deep as the value nests (parseJson's documents: at most kMaxNesting).
void dismantle(Json& value) noexcept;

// A parsed document, dismantled before it is destroyed (also when a reader's exception unwinds past it).
class Document {
 public:
  explicit Document(Json&& value) noexcept : value_(std::move(value)) {}
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;
  ~Document() { dismantle(value_); }
  const Json& operator*() const noexcept { return value_; }

 private:
  Json value_;
};

[[noreturn]] void fail(const std::string& path, const std::string& problem);
// "path.key" ("key" at a document's top) and "path[3]".
std::string member(const std::string& path, const std::string& key);
std::string element(const std::string& path, size_t index);
// How a message names a value it refuses: a string quoted (shortened when long), any other scalar as JSON, an array
// or an object by kind (and size): "\"x\"", "true", "2.5", "null", "array of 2 elements", "object".
std::string describe(const Json& value);
// "<path>: unknown <what> \"<name>\" (allowed: <allowed>)".
[[noreturn]] void failUnknown(const std::string& path, const std::string& what, const std::string& name,
                              const std::string& allowed);

// Typed values; each throws "<path>: must be ..., got <describe(value)>".
// Finite and at most kMaxMagnitude in magnitude.
double readNumber(const Json& value, const std::string& path);
std::vector<double> readNumbers(const Json& value, const std::string& path);  // any count
std::vector<double> readNumbers(const Json& value, const std::string& path, size_t count);
glm::dvec3 readVec3(const Json& value, const std::string& path);
// A number without a fractional part, exactly representable (at most 2^53 in magnitude).
double readWholeNumber(const Json& value, const std::string& path);
bool readBool(const Json& value, const std::string& path);
std::string readString(const Json& value, const std::string& path);
std::string readNonEmptyString(const Json& value, const std::string& path);
const Json& readArray(const Json& value, const std::string& path);
// An array of at most `most` elements (limits.hpp): "<path>: at most 10000 <what>, got 10001".
const Json& readArray(const Json& value, const std::string& path, size_t most, const char* what);
// A string naming one of `allowed` (for the message "must be a string (one of <allowed>)"); the caller looks it up
// and calls failUnknown when it is none of them.
std::string readChoice(const Json& value, const std::string& path, const std::string& allowed);

// A value of an enum by its name in the enum's (value, name) table (enum_names.hpp); `what` names the kind for the
// message: "dh.convention: unknown convention \"distal\" (allowed: standard, modified)".
template <typename Enum, size_t N>
Enum readEnum(const Json& value, const std::string& path, const char* what,
              const std::pair<Enum, const char*> (&names)[N]) {
  const std::string allowed = enumNames(names);
  const std::string name = readChoice(value, path, allowed);
  const std::optional<Enum> found = enumFromName(names, name);
  if (!found) failUnknown(path, what, name, allowed);
  return *found;
}

// An object whose keys are all among `allowed`, and its members by key with their field paths.
class JsonObject {
 public:
  // Throws "<name>: must be an object, got ..." or "<path>.<key>: unknown key (allowed: a, b, c)". `name` stands for
  // the object itself in messages and defaults to `path`; a document's top level has path "" and a name ("scene").
  JsonObject(const Json& value, const std::string& path, const std::vector<const char*>& allowed,
             const std::string& name = "");

  const Json* find(const char* key) const;  // nullptr when absent
  // Throws "<path>.<key>: missing (must be <expected>)".
  const Json& require(const char* key, const std::string& expected) const;
  std::string path(const std::string& key) const { return member(path_, key); }
  // How messages name the object itself.
  const std::string& name() const { return name_; }
  const Json& value() const { return value_; }

 private:
  const Json& value_;
  std::string path_;
  std::string name_;
};

}  // namespace ikplay::json
