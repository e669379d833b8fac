// SPDX-License-Identifier: Apache-2.0
// src/io/oiio_loader.hpp — finding and opening liblanecast_oiio.so once (src/io/oiio_module.hpp).
//
// Where it looks, first match wins: only the file LANECAST_OIIO_MODULE names, when set; else
// beside the code that loads it (liblanecast_io.so, or the executable) and beside the running
// executable, in their lanecast/ subdirectories, and in ../LIBDIR/lanecast/ from them (an
// installed executable in bin/); last in the install prefix's LIBDIR/lanecast/.
#pragma once

#include "src/io/oiio_module.hpp"

namespace lanecast {

// The module's table, opened on the first call (thread-safe; later calls return the same
// table). Throws std::runtime_error("cannot load the OpenImageIO module ...: <why>; it reads and
// writes every image format but PNG output") when no candidate opens.
const oiio_module::Table& oiio_module_table();

}  // namespace lanecast
