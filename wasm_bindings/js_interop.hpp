// Shared pieces of the bindings (plain WebAssembly exports): C++ exceptions become JS Errors without leaking, results
// wait in the heap for JS to copy.
#pragma once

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

// How an error crosses to JS: never as a throw. A JS exception thrown through C++ skips the destructors of every C++
// frame it passes (with embind, about 1.2 kB a call; a refused solver's whole state). So a failed call returns a
// default value and leaves its message here, with `pending` set; the JS face (boundary.mjs) reads the block after
// every call and throws the Error once the call has returned and freed everything. The block is static and raising
// or reading an error allocates nothing: after an allocation failed, the heap may not have the few hundred bytes a
// message string would take either.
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

// Called inside a catch block: the exception being handled as CallError (a bad_alloc as raiseOutOfMemory, another
// std::exception by its message, anything else as raiseInternalError). One function for every guarded call, so each
// of them holds one handler instead of three.
void raiseCaught(const char* what) noexcept;

// Runs `body`; a C++ exception becomes CallError (see there) and a default value, so the module stays usable. `what`
// names the work for an allocation failure: "out of memory while building the solver (...)".
template <typename Body>
auto guarded(const char* what, Body&& body) noexcept -> decltype(body()) {
  using Result = decltype(body());
  if (!MemoryReserve::block) MemoryReserve::refill();
  try {
    return body();
  } catch (...) {
    raiseCaught(what);
  }
  if constexpr (!std::is_void_v<Result>) return Result{};
}

template <typename Body>
auto guarded(Body&& body) noexcept -> decltype(body()) {
  return guarded("answering the call", std::forward<Body>(body));
}

// Where a structured result waits for JS (the plain exports return no objects): JSON text (json_text.hpp) or numbers,
// which JS reads through `block` (its address is fixed, known to JS once) and copies out, then frees with
// ikplay_output_release. Freed after every read, not kept: a scene's text (1.9 MB for 10,000 links) held until the
// next call would stay allocated for as long as the module is idle.
struct Output {
  struct Block {
    unsigned text;  // byte address of the UTF-8 text
    unsigned textLength;
    unsigned numbers;  // byte address of the doubles
    unsigned numberCount;
  };
  static inline Block block{};
  static inline std::string text;
  static inline std::vector<double> numbers;
  // Points the block at what the call wrote.
  static void publish() noexcept {
    block = {static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(text.data())), static_cast<unsigned>(text.size()),
             static_cast<unsigned>(reinterpret_cast<std::uintptr_t>(numbers.data())),
             static_cast<unsigned>(numbers.size())};
  }
  static void release() noexcept {
    std::string().swap(text);
    std::vector<double>().swap(numbers);
    block = {};
  }
};

// Runs `write(context)`, which writes the result into Output, under `guarded`: a failure (a full heap, say) frees what
// was written and leaves the CallError for JS.
void outputFrom(const char* what, void (*write)(void*), void* context) noexcept;

// outputFrom for a lambda (one guarded body for every call with a structured result).
template <typename Write>
void output(const char* what, Write&& write) noexcept {
  outputFrom(
      what, [](void* context) { (*static_cast<std::remove_reference_t<Write>*>(context))(); }, &write);
}

// A pointer and a count from JS as the vector the core reads.
inline std::vector<double> numbersArgument(const double* values, int count) {
  return count > 0 ? std::vector<double>(values, values + count) : std::vector<double>();
}

}  // namespace ikplay::wasm
