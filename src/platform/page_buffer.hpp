// SPDX-License-Identifier: Apache-2.0
// src/platform/page_buffer.hpp — large uninitialised buffers on transparent huge pages.
//
// A frame's pixel, depth and hit buffers (35 MB at 1920 x 1080) are written once, pixel by
// pixel, by the renderer. In 4 KiB pages that is ~8,600 page faults, each a trip through the
// kernel (expensive under a hypervisor); on 2 MiB pages it is ~20. Debian's default THP mode is
// `madvise`, so a buffer of 2 MiB or more is aligned to 2 MiB and advised MADV_HUGEPAGE; where
// the kernel declines, it is an ordinary buffer. The contents are not initialised: the caller
// writes every element before reading it.
#pragma once

#include "src/internal_api.hpp"

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

namespace lanecast::platform {

struct FreeDeleter {
    void operator()(void* p) const noexcept { std::free(p); }
};
template <class T>
using PageBuffer = std::unique_ptr<T[], FreeDeleter>;

// n uninitialised bytes, aligned to 64 (to 2 MiB, and advised for huge pages, when n >= 2 MiB).
// Throws std::bad_alloc.
LANECAST_INTERNAL_API void* allocate_pages(std::size_t bytes);  // lanecast_io's PNG writer calls it

// n uninitialised elements of a trivially copyable type. Throws std::bad_alloc.
template <class T>
PageBuffer<T> make_page_buffer(std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_alloc();
    return PageBuffer<T>(static_cast<T*>(allocate_pages(n * sizeof(T))));
}

}  // namespace lanecast::platform
