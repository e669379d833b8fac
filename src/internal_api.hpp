// SPDX-License-Identifier: Apache-2.0
// src/internal_api.hpp — LANECAST_INTERNAL_API: internal functions one lanecast component
// calls in another.
//
// lanecast's sources compile with hidden visibility, so a shared build exports only what is
// marked. The public API is marked LANECAST_API (include/lanecast/export.hpp). The JSON loader
// (lanecast_scene_json) also calls a few internals of the core (the memory budget, the
// tessellators, effect and accuracy names, scene_from_description) and of lanecast_io (mesh
// import, height-map images): those are marked LANECAST_INTERNAL_API so the shared libraries
// export them as well. They are not public
// API: no installed header declares them and they may change in any release. Mark a function
// here only when another component's source calls it (nm -u of that component's objects).
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define LANECAST_INTERNAL_API __attribute__((visibility("default")))
#else
#define LANECAST_INTERNAL_API
#endif
