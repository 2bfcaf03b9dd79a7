// Shared pieces of the libFuzzer targets: the input as text, and the two properties every target
// checks besides "no crash": a rejection is our Error type (anything else escapes and libFuzzer
// reports it), and what is accepted reads back to the same value after writing (round trip).
//   extern "C" int LLVMFuzzerTestOneInput(const uint8_t* d, size_t n) { return fuzzOne(d, n, [](const std::string& t) { ... }); }
//   requireProperty(back == value, "written and read again, the structure differs");
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/errors.hpp"

namespace trussmorph::fuzz {

// Aborts (a crash to libFuzzer) with `what` when a property fails.
inline void requireProperty(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "property failed: %s\n", what);
  std::abort();
}

// Runs `body` on the input as text; our Error is an accepted outcome, every other exception
// escapes.
template <typename Body>
int fuzzOne(const std::uint8_t* data, std::size_t size, Body&& body) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    body(text);
  } catch (const Error&) {
  }
  return 0;
}

}  // namespace trussmorph::fuzz
