// The JSON text the plain exports hand JS for structured results (JS reads it with TextDecoder and JSON.parse): a
// compact writer into one string, with numbers at full double precision (%.17g, which JSON.parse reads back to the
// same double). JSON has no literal for the values that are not finite, so +-infinity is written 1e999 / -1e999 (which
// JSON.parse reads as +-Infinity) and NaN as the string "\ud800" (a lone surrogate: no text the core writes is one,
// since it writes UTF-8), which boundary.mjs's reader turns back into NaN.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ikplay::wasm {

class JsonText {
 public:
  // With `numbers`, number lists go there rather than into the text (see numbers()).
  explicit JsonText(std::string& out, std::vector<double>* numbers = nullptr) : out_(out), numbers_(numbers) {}

  JsonText& open(char bracket) {
    separate();
    out_ += bracket;
    first_ = true;
    return *this;
  }
  JsonText& close(char bracket) {
    out_ += bracket;
    first_ = false;
    return *this;
  }
  // An object member's key; its value follows with one of the calls below.
  JsonText& key(const char* name) {
    separate();
    out_ += '"';
    out_ += name;
    out_ += "\":";
    first_ = true;
    return *this;
  }
  JsonText& number(double v) {
    separate();
    if (std::isnan(v)) {
      out_ += "\"\\ud800\"";
    } else if (std::isinf(v)) {
      out_ += v > 0 ? "1e999" : "-1e999";
    } else {
      char text[32];
      const int size = std::snprintf(text, sizeof text, "%.17g", v);
      out_.append(text, static_cast<size_t>(size));
    }
    return *this;
  }
  JsonText& integer(long long v) {
    separate();
    out_ += std::to_string(v);
    return *this;
  }
  JsonText& boolean(bool v) {
    separate();
    out_ += v ? "true" : "false";
    return *this;
  }
  JsonText& null() {
    separate();
    out_ += "null";
    return *this;
  }
  JsonText& string(const std::string& v) {
    separate();
    out_ += '"';
    for (const char c : v) {
      const auto u = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (u < 0x20) {
        char escape[8];
        std::snprintf(escape, sizeof escape, "\\u%04x", u);
        out_ += escape;
      } else {
        out_ += c;
      }
    }
    out_ += '"';
    return *this;
  }
  // Pre-written JSON (a core writer's text) as the next value.
  JsonText& raw(const std::string& text) {
    separate();
    out_ += text;
    return *this;
  }
  // A list of numbers: in the text, or with a numbers sink appended to it and written {"at": i, "count": n}, where JS
  // copies it from as a Float64Array (boundary.mjs; %.17g text costs about 0.2 µs a number to write and read back).
  template <typename Numbers>
  JsonText& numbers(const Numbers& values) {
    if (numbers_) {
      const size_t at = numbers_->size();
      for (const auto v : values) numbers_->push_back(static_cast<double>(v));
      open('{');
      key("at").integer(static_cast<long long>(at));
      key("count").integer(static_cast<long long>(numbers_->size() - at));
      return close('}');
    }
    open('[');
    for (const auto v : values) number(static_cast<double>(v));
    return close(']');
  }
  template <typename Integers>
  JsonText& integers(const Integers& values) {
    open('[');
    for (const auto v : values) integer(static_cast<long long>(v));
    return close(']');
  }
  JsonText& strings(const std::vector<std::string>& values) {
    open('[');
    for (const std::string& v : values) string(v);
    return close(']');
  }

 private:
  void separate() {
    if (!first_) out_ += ',';
    first_ = false;
  }

  std::string& out_;
  std::vector<double>* numbers_;
  bool first_ = true;
};

}  // namespace ikplay::wasm
