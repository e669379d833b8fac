// SPDX-License-Identifier: Apache-2.0
// lanecast/export.hpp — LANECAST_API: the mark on every public class and free function.
//
// lanecast's own sources are compiled with hidden visibility, so a shared build
// (-DBUILD_SHARED_LIBS=ON) exports exactly what the public headers mark LANECAST_API and
// nothing of the internals. Marked classes export their members, vtable and type info (so an
// Error thrown inside the library is caught by type in the caller). In a static build the
// marked symbols keep default visibility too: a caller that links lanecast into a shared
// library of its own re-exports them unless it links with --exclude-libs.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define LANECAST_API __attribute__((visibility("default")))
#else
#define LANECAST_API
#endif
