// STPLAN_ASSERT(condition): an internal invariant, not an input check (bad
// input gets an exception naming the field). Checked, with a message and
// abort(), where STPLAN_CHECK_INVARIANTS is defined: the sanitizer build
// (CMake option STPLAN_SANITIZE) and the fuzzers; compiled out elsewhere, so
// the Release planner pays nothing for it.
#pragma once

#ifdef STPLAN_CHECK_INVARIANTS
#include <cstdio>
#include <cstdlib>
#define STPLAN_ASSERT(condition)                                                                      \
  do {                                                                                                \
    if (!(condition)) {                                                                               \
      std::fprintf(stderr, "%s:%d: internal invariant failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                                   \
    }                                                                                                 \
  } while (false)
#else
#define STPLAN_ASSERT(condition) \
  do {                           \
    (void)sizeof(condition);     \
  } while (false)
#endif
