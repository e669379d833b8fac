// SPDX-License-Identifier: Apache-2.0
// src/io/oiio_loader.hpp — finding and opening liblanecast_oiio.so once (src/io/oiio_module.hpp).
//
// Where it looks, first match wins: the file LANECAST_OIIO_MODULE names; beside the code that
// loads it (the executable, or liblanecast_io.so) and in its lanecast/ subdirectory; in
// ../LIBDIR/lanecast/ from there (an installed executable in bin/); in the install prefix's
// LIBDIR/lanecast/ (a static lanecast_io linked into a program elsewhere).
#pragma once

#include "src/io/oiio_module.hpp"

namespace lanecast {

// The module's table, opened on the first call (thread-safe; later calls return the same
// table). Throws std::runtime_error("cannot load the OpenImageIO module ...: <why>; it reads and
// writes every image format but PNG output") when no candidate opens.
const oiio_module::Table& oiio_module_table();

}  // namespace lanecast
