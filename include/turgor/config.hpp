#pragma once
/// \file
/// Every turgor macro lives here, prefixed TURGOR_.
#include <cstdio>
#include <cstdlib>

// The version, in one place: CMakeLists.txt reads these three lines.
#define TURGOR_VERSION_MAJOR 0
#define TURGOR_VERSION_MINOR 4
#define TURGOR_VERSION_PATCH 0
#define TURGOR_STRINGIFY_DETAIL(x) #x
#define TURGOR_STRINGIFY(x) TURGOR_STRINGIFY_DETAIL(x)
/// "MAJOR.MINOR.PATCH", e.g. written into checkpoints.
#define TURGOR_VERSION_STRING                                                            \
  TURGOR_STRINGIFY(TURGOR_VERSION_MAJOR)                                                 \
  "." TURGOR_STRINGIFY(TURGOR_VERSION_MINOR) "." TURGOR_STRINGIFY(TURGOR_VERSION_PATCH)

/// Hot-path invariant check. Off unless TURGOR_ENABLE_ASSERTS is defined (tests define it);
/// a user may define TURGOR_ASSERT before including turgor to route failures elsewhere.
#ifndef TURGOR_ASSERT
#ifdef TURGOR_ENABLE_ASSERTS
#define TURGOR_ASSERT(cond)                                                              \
  do {                                                                                   \
    if (!(cond)) {                                                                       \
      std::fprintf(stderr, "turgor assertion failed: %s (%s:%d)\n", #cond, __FILE__,     \
                   __LINE__);                                                            \
      std::abort();                                                                      \
    }                                                                                    \
  } while (false)
#else
#define TURGOR_ASSERT(cond) ((void)0)
#endif
#endif

/// Placed after a lambda's parameter list (or before a function) in the hottest loops: asks
/// GCC and Clang to inline the body into its single call site, which they otherwise decline
/// inside very large functions such as BasicCell::compute_rates (measured: docs/performance.md).
#if defined(__GNUC__) || defined(__clang__)
#define TURGOR_ALWAYS_INLINE __attribute__((always_inline))
#else
#define TURGOR_ALWAYS_INLINE
#endif
