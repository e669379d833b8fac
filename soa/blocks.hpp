// SPDX-License-Identifier: Apache-2.0
// soa/blocks.hpp — blocked SoA storage (AoSoA): a table's float fields in blocks of kBlockWidth
// primitives, one column per field inside each block.
//
// Why not one AlignedVector per field: a kernel that broadcasts one primitive to every lane
// (rays varying) reads all of that primitive's fields, and with one array per field it needs one
// base pointer per field. A clipped quadric has 17 (centre, ten coefficients, a clip row): more
// than x86-64's general registers hold beside the loop's own, so GCC reloads the pointers from the
// stack on every call. In blocks,
// field f of primitive i sits at a constant offset f * kBlockWidth from the primitive's slot, so
// the kernel needs one pointer and one index. Inside a block the fields are still columns, so
// width_v<V> consecutive primitives (any lane type up to 16 lanes) starting at a multiple of the
// width could be loaded as one aligned packet (no kernel reads quadrics that way yet), and
// gathers take block_slot'ed indices. Embree's Triangle4/Triangle8 leaves
// are laid out the same way (groups of 4 or 8 triangles, SoA inside a group).
//
// Fields is an enum class with a final enumerator `count`; FieldBlocks<Fields> holds
// blocks for padded_size(n) primitives (padding slots are zero, like padded columns). Gathers
// index floats with int32 lanes, so a gathered table holds fewer than 2^31 / kFields primitives
// (165 million quadrics).
#pragma once

#include "soa/aligned.hpp"

#include <cstddef>
#include <cstdint>

namespace lanecast {

inline constexpr std::size_t kBlockWidth = 16;  // >= the widest lane type (floatv16)
static_assert(kBlockWidth % simd::kWidestNative == 0, "a block holds whole packets of the widest lane type");

template <class Fields>
struct FieldBlocks {
    static constexpr std::size_t kFields = static_cast<std::size_t>(Fields::count);
    static constexpr std::size_t kStride = kBlockWidth * kFields;  // floats per block
    AlignedVector<float> data;

    void resize(std::size_t n) { data.assign((padded_size(n) + kBlockWidth - 1) / kBlockWidth * kStride, 0.0f); }

    // Primitive i's slot: its first field; field f is at slot(i) + f * kBlockWidth.
    static constexpr std::size_t slot(std::size_t i) noexcept { return i / kBlockWidth * kStride + i % kBlockWidth; }
    static constexpr std::size_t offset(Fields f) noexcept { return static_cast<std::size_t>(f) * kBlockWidth; }

    float& at(Fields f, std::size_t i) noexcept { return data[slot(i) + offset(f)]; }
    float at(Fields f, std::size_t i) const noexcept { return data[slot(i) + offset(f)]; }
    // Primitive i's fields, read with field_broadcast (one base pointer for all of them).
    const float* field_base(std::size_t i) const noexcept { return data.data() + slot(i); }
};

// Field f of the primitive whose field_base pointer is p, broadcast to every lane.
template <class V, class Fields>
inline V field_broadcast(const float* p, Fields f) noexcept {
    return V(p[static_cast<std::size_t>(f) * kBlockWidth]);
}

// Field f of the primitives `index` (one per lane).
template <class V, class Fields>
inline V gather_field(const FieldBlocks<Fields>& b, Fields f, const simd::index_t<V>& index) noexcept {
    constexpr auto width = static_cast<std::int32_t>(kBlockWidth);
    constexpr auto stride = static_cast<std::int32_t>(FieldBlocks<Fields>::kStride);
    return simd::gather<V>(b.data.data() + FieldBlocks<Fields>::offset(f), simd::block_slot<width, stride>(index));
}

}  // namespace lanecast
