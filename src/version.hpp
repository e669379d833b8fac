// SPDX-License-Identifier: Apache-2.0
// src/version.hpp — the lanecast version (the statistics JSON's "version" field).
#pragma once

namespace lanecast {
inline constexpr const char* kVersionString = "0.1.0";
}
