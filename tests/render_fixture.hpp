// SPDX-License-Identifier: Apache-2.0
// tests/render_fixture.hpp — rendering whole frames in tests and comparing them bit for bit.
#pragma once

#include "src/render/render_image.hpp"

#include <cstring>
#include <vector>

namespace lanecast::testing {

// A frame and the rays it traced.
struct Rendered {
    Framebuffer fb;
    RayCounts rays;
};
inline Rendered render_counted(const CompiledScene& s, Backend backend = Backend::simd, int threads = 2) {
    Rendered r;
    RenderOptions o;
    o.backend = backend;
    o.threads = threads;
    r.rays = render_image(s, o, r.fb);
    return r;
}

inline Framebuffer render_frame(const CompiledScene& s, Backend backend, int threads) {
    Framebuffer fb;
    RenderOptions o;
    o.backend = backend;
    o.threads = threads;
    render_image(s, o, fb);
    return fb;
}

template <class A, class B>  // any two contiguous float buffers (framebuffer channels, vectors)
inline bool same_bits(const A& a, const B& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// Colour, primary depth and hit flags all identical to the bit.
inline bool same_image_bits(const Framebuffer& a, const Framebuffer& b) {
    return same_bits(a.rgb, b.rgb) && same_bits(a.depth, b.depth) && a.hit == b.hit;
}

}  // namespace lanecast::testing
