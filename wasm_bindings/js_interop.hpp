// Shared pieces of the embind layer: C++ exceptions become JS Errors without leaking, typed arrays cross in one copy.
#pragma once

#include <emscripten/val.h>

#include <cstdint>
#include <cstring>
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
// JS face (boundary.mjs) reads the block after every call and throws the Error once the call has returned and freed
// everything. The block is static and raising or reading an error allocates nothing: after an allocation failed, the
// heap may not have the few hundred bytes a message string would take either.
struct CallError {
  // Messages name a field and say what is wrong; one that echoes a huge input is cut to this many bytes.
  static constexpr size_t kLongest = 1000;
  // What JS reads: the flag, the message's length in bytes, and its UTF-8 text (cut messages end in "...").
  struct Block {
    int pending;
    int length;
    char text[kLongest + 4];
  };
  static inline Block block{};
  static void set(const char* text, size_t size);
  static void set(const std::string& text) { set(text.data(), text.size()); }
};

inline void CallError::set(const char* text, size_t size) {
  size_t end = size;
  if (size > kLongest) {
    end = kLongest;
    while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;  // not inside a UTF-8 character
  }
  std::memcpy(block.text, text, end);
  if (end < size) {
    std::memcpy(block.text + end, "...", 3);
    end += 3;
  }
  block.length = static_cast<int>(end);
  block.pending = 1;
}

// Room held back for the work an allocation failure itself needs: on a heap filled to its last bytes, throwing
// std::bad_alloc (its exception object) and unwinding could not allocate either, and the module aborted. The
// new-handler frees it before bad_alloc is thrown; the next guarded call takes it back once the heap has room again.
struct MemoryReserve {
  static constexpr size_t kBytes = 1u << 20;
  static inline void* block = nullptr;
  static void refill() noexcept;
};

// Raises the error for an allocation that failed: what was being built, and the heap it could not grow.
void raiseOutOfMemory(const char* what) noexcept;
// Raises "internal error while <what>" (an exception that is no std::exception).
void raiseInternalError(const char* what) noexcept;

// Runs `body`; a C++ exception becomes CallError (see there) and a default value, so the module stays usable. `what`
// names the work for an allocation failure: "out of memory while building the solver (...)".
template <typename Body>
auto guarded(const char* what, Body&& body) noexcept -> decltype(body()) {
  using Result = decltype(body());
  if (!MemoryReserve::block) MemoryReserve::refill();
  try {
    return body();
  } catch (const std::bad_alloc&) {
    raiseOutOfMemory(what);
  } catch (const std::exception& e) {
    CallError::set(e.what(), std::strlen(e.what()));
  } catch (...) {
    raiseInternalError(what);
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

// A JS string of UTF-8 `text`, decoded from the heap where it stands: embind's copy of a returned std::string (or a
// val made from one) mallocs without checking for failure, and a large text may not fit a full heap.
inline emscripten::val toJsString(const std::string& text) {
  static const emscripten::val decoder = emscripten::val::global("TextDecoder").new_(emscripten::val("utf-8"));
  const auto* bytes = reinterpret_cast<const unsigned char*>(text.data());
  return decoder.call<emscripten::val>("decode", emscripten::val(emscripten::typed_memory_view(text.size(), bytes)));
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
