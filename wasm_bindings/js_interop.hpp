// Shared pieces of the embind layer: C++ exceptions become JS Errors without leaking, typed arrays cross in one copy.
#pragma once

#include <emscripten/val.h>

#include <cstdint>
#include <exception>
#include <new>
#include <string>
#include <type_traits>
#include <utility>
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

// How an error crosses to JS: never as a throw. A JS exception thrown through C++ (val::throw_) skips embind's
// cleanup of the call's arguments and the destructors of every C++ frame it passes (about 1.2 kB a call; a refused
// solver's whole state). So a failed call returns a default value and leaves its message here, with `pending` set; the
// JS face (boundary.mjs) reads the flag after every call and throws the Error once the call has returned and freed
// everything.
struct CallError {
  static inline int pending = 0;
  static inline std::string message;
  // Messages name a field and say what is wrong; one that echoes a huge input is cut to this many bytes.
  static constexpr size_t kLongest = 1000;
  static void set(const std::string& text);
};

inline void CallError::set(const std::string& text) {
  if (text.size() <= kLongest) {
    message = text;
  } else {
    size_t end = kLongest;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;  // not inside a UTF-8 character
    message = text.substr(0, end) + "...";
  }
  pending = 1;
}

// The message for an allocation that failed: what was being built, and the heap it could not grow.
std::string outOfMemoryMessage(const char* what);

// Runs `body`; a C++ exception becomes CallError (see there) and a default value, so the module stays usable. `what`
// names the work for an allocation failure: "out of memory while building the solver (...)".
template <typename Body>
auto guarded(const char* what, Body&& body) noexcept -> decltype(body()) {
  using Result = decltype(body());
  try {
    return body();
  } catch (const std::bad_alloc&) {
    CallError::set(outOfMemoryMessage(what));
  } catch (const std::exception& e) {
    CallError::set(e.what());
  } catch (...) {
    CallError::set(std::string("internal error while ") + what);
  }
  if constexpr (std::is_same_v<Result, emscripten::val>) {
    return emscripten::val::undefined();
  } else if constexpr (!std::is_void_v<Result>) {
    return Result{};
  }
}

template <typename Body>
auto guarded(Body&& body) noexcept -> decltype(body()) {
  return guarded("answering the call", std::forward<Body>(body));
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
