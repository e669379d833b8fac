// SPDX-License-Identifier: Apache-2.0
// src/render/tile_order.hpp — the order in which the pixels of a tile become rays.
//
// Packet traversal (src/accel/traverse.hpp, traverse_tile.hpp) takes consecutive groups of 8 rays
// as one packet, so the ray order decides the packets' shape. Compact packets touch fewer BVH
// nodes and leaves than long thin ones (the footprint of a packet against a box of side b is
// about (w + b)(h + b) for a w x h packet, smallest when w and h are close). Pixels are therefore
// listed in blocks of 4 x 2 (one packet of 8 lanes), blocks row by row inside the tile; an 8 x 8
// tile becomes 8 packets of 4 x 2, the shape Embree's 8-wide packet API documents as well.
// A 4 x 2 block spans less of the image than an 8 x 1 row, so its packet box is tighter.
// Partial tiles at the image border keep the same order, blocks clipped.
// Every ray is the pixel's own camera ray: the order changes speed, never a result.
#pragma once

namespace lanecast {

inline constexpr int kPacketBlockWidth = 4;
inline constexpr int kPacketBlockHeight = 2;

// Calls f(dx, dy) for every pixel offset of a width x height tile in packet order.
template <class F>
inline void for_each_tile_pixel(int width, int height, F&& f) {
    for (int by = 0; by < height; by += kPacketBlockHeight)
        for (int bx = 0; bx < width; bx += kPacketBlockWidth)
            for (int y = by; y < by + kPacketBlockHeight && y < height; ++y)
                for (int x = bx; x < bx + kPacketBlockWidth && x < width; ++x) f(x, y);
}

}  // namespace lanecast
