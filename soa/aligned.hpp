// SPDX-License-Identifier: Apache-2.0
// soa/aligned.hpp — 64-byte aligned column storage padded to the lane width.
//
// Every SoA column is an AlignedVector whose length is padded_size(count): a multiple of
// simd::kPadWidth (32: twice the widest batch of any target, for simd::Lockstep), so
// a packet load of any lane type at any multiple of its width is aligned and in bounds. What the
// padding lanes hold is each table's business (rays: an empty interval; primitives: a degenerate
// record that can never be hit). The allocator is written here, not taken from xsimd, because
// only soa/lanes.hpp may see xsimd and its default alignment follows the TU's -march.
#pragma once

#include "soa/lanes.hpp"

#include <cstddef>
#include <new>
#include <vector>

namespace lanecast {

inline constexpr std::size_t kAlignment = 64;  // a cache line; >= the 32 bytes AVX2 needs

template <class T>
struct AlignedAllocator {
    using value_type = T;
    AlignedAllocator() noexcept = default;
    template <class U>
    AlignedAllocator(const AlignedAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{kAlignment}));
    }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete(p, std::align_val_t{kAlignment}); }

    template <class U>
    bool operator==(const AlignedAllocator<U>&) const noexcept { return true; }
};

template <class T>
using AlignedVector = std::vector<T, AlignedAllocator<T>>;

// The smallest multiple of the widest lane width (simd::kPadWidth) that holds n elements.
constexpr std::size_t padded_size(std::size_t n) noexcept {
    return (n + simd::kPadWidth - 1) / simd::kPadWidth * simd::kPadWidth;
}

}  // namespace lanecast
