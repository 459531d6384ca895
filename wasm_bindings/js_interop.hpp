// Shared pieces of the embind layer: C++ exceptions become JS Errors, typed arrays cross in one copy.
#pragma once

#include <emscripten/val.h>

#include <cstdint>
#include <exception>
#include <string>
#include <vector>

namespace ikplay::wasm {

// A member that counts the binding objects alive on the C++ side, so tests can check that dispose() frees all.
struct LiveObject {
  LiveObject() { ++count; }
  LiveObject(const LiveObject&) = delete;
  LiveObject& operator=(const LiveObject&) = delete;
  ~LiveObject() { --count; }
  static inline int count = 0;
};

[[noreturn]] inline void throwJsError(const std::string& message) {
  emscripten::val::global("Error").new_(emscripten::val(message)).throw_();
  __builtin_unreachable();
}

// Runs `body`, turning any C++ exception into a JS Error with its message, so the module stays usable. The JS throw
// happens after the catch block has ended, so the C++ exception and everything unwound before it are freed first.
template <typename Body>
auto guarded(Body&& body) -> decltype(body()) {
  std::string message;
  try {
    return body();
  } catch (const std::exception& e) {
    message = e.what();
  }
  throwJsError(message);
}

// A JS array or typed array of numbers as a vector. Non-numbers become NaN, which the core rejects by field name.
inline std::vector<double> toVector(const emscripten::val& array) { return emscripten::vecFromJSArray<double>(array); }

inline emscripten::val toFloat64Array(const double* data, size_t size) {
  emscripten::val out = emscripten::val::global("Float64Array").new_(size);
  out.call<void>("set", emscripten::val(emscripten::typed_memory_view(size, data)));
  return out;
}

inline emscripten::val toFloat64Array(const std::vector<double>& values) {
  return toFloat64Array(values.data(), values.size());
}

inline emscripten::val toInt32Array(const std::vector<int>& values) {
  emscripten::val out = emscripten::val::global("Int32Array").new_(values.size());
  out.call<void>("set", emscripten::val(emscripten::typed_memory_view(values.size(), values.data())));
  return out;
}

inline emscripten::val toUint8Array(const std::vector<std::uint8_t>& values) {
  emscripten::val out = emscripten::val::global("Uint8Array").new_(values.size());
  out.call<void>("set", emscripten::val(emscripten::typed_memory_view(values.size(), values.data())));
  return out;
}

inline emscripten::val toStringArray(const std::vector<std::string>& values) {
  emscripten::val out = emscripten::val::array();
  for (const std::string& v : values) out.call<void>("push", emscripten::val(v));
  return out;
}

}  // namespace ikplay::wasm
