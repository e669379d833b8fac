// SPDX-License-Identifier: Apache-2.0
// src/version.hpp — the lanecast version (the statistics JSON's "version" field).
//
// The value comes from the generated lanecast/version.hpp (project(VERSION) in CMakeLists.txt),
// the one place the version is defined.
#pragma once

#include "lanecast/version.hpp"

namespace lanecast {
inline constexpr const char* kVersionString = LANECAST_VERSION_STRING;
}
