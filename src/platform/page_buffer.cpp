// SPDX-License-Identifier: Apache-2.0
// src/platform/page_buffer.cpp — see page_buffer.hpp.
#include "src/platform/page_buffer.hpp"

#include <sys/mman.h>

namespace lanecast::platform {

void* allocate_pages(std::size_t bytes) {
    constexpr std::size_t kHugePage = std::size_t{2} << 20;
    const bool huge = bytes >= kHugePage;
    const std::size_t alignment = huge ? kHugePage : 64;
    const std::size_t rounded = (bytes + alignment - 1) / alignment * alignment;  // aligned_alloc's contract
    if (rounded < bytes) throw std::bad_alloc();
    void* p = std::aligned_alloc(alignment, rounded == 0 ? alignment : rounded);
    if (!p) throw std::bad_alloc();
    if (huge) (void)::madvise(p, rounded, MADV_HUGEPAGE);  // advice: a refusal leaves 4 KiB pages
    return p;
}

}  // namespace lanecast::platform
