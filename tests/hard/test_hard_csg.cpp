// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_csg.cpp — T-CSG1, coincident CSG faces (src/geometry/csg.hpp).
//
// Two boxes sharing a face in a union, and a box with a box subtracted that shares its front
// face. Along a ray both shared faces are crossed at exactly one t by two leaves at once. The
// kernel flips every leaf crossing at that t together and evaluates the expression once, so the
// union's internal face is never a hit (from outside, or from inside as a refraction ray
// starts) and the subtracted box opens its hole in the front face (the hit is the hole's floor).
// The naive variant, the same crossings taken one leaf at a time (what a CSG of separate
// objects, or events sorted without ties, does), reports the internal face and closes the hole:
// the case has teeth. The same difference written as an intersection with an inverse child
// gives the same hits bit for bit. In simd::floatv packets, as the renderer runs them.
#include "src/geometry/csg.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;

namespace {

const Affine3 kId = Affine3::identity();

CsgNode op(CsgNode::Op o, std::vector<CsgNode> children) {
    CsgNode n;
    n.op = o;
    n.children = std::move(children);
    return n;
}

// The first change of the object's value along one float ray with every leaf's crossings taken
// one at a time, in leaf order on ties: the naive event loop.
bool naive_first(const CsgSoA& s, const CsgNode& root, const RayPacket<float>& ray, float& t_hit) {
    const std::size_t n = static_cast<std::size_t>(s.leaf_count[0]);
    std::vector<std::pair<float, std::size_t>> events;
    std::vector<bool> in(n);
    const Vec3<float> inv{1 / ray.dir.x, 1 / ray.dir.y, 1 / ray.dir.z};
    float tl = ray.t_min, t_end = ray.t_max;
    const float lo[3] = {s.bound_lo_x[0], s.bound_lo_y[0], s.bound_lo_z[0]};
    const float hi[3] = {s.bound_hi_x[0], s.bound_hi_y[0], s.bound_hi_z[0]};
    csg_clip_to_box(ray.org, inv, lo, hi, tl, t_end);
    if (!(tl <= t_end)) return false;
    for (std::size_t k = 0; k < n; ++k) {
        float x[2];
        in[k] = csg_leaf_crossings<2>(s, k, ray, inv, tl, t_end, x);
        for (float t : x)
            if (t > tl && t <= t_end) events.push_back({t, k});
    }
    std::stable_sort(events.begin(), events.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    const auto value = [&](const auto& self, const CsgNode& node, std::size_t& next) -> bool {
        if (node.op == CsgNode::Op::leaf) return in[next++];
        if (node.op == CsgNode::Op::complement) return !self(self, node.children.front(), next);
        bool v = false;
        for (std::size_t c = 0; c < node.children.size(); ++c) {
            const bool x = self(self, node.children[c], next);
            v = c == 0 ? x : node.op == CsgNode::Op::union_ ? (v || x) : node.op == CsgNode::Op::intersection ? (v && x) : (v && !x);
        }
        return v;
    };
    std::size_t next = 0;
    bool state = value(value, root, next);
    for (const auto& [t, k] : events) {
        in[k] = !in[k];
        next = 0;
        if (value(value, root, next) != state) {
            t_hit = t;
            return true;
        }
    }
    return false;
}

struct Count {
    int rays = 0, kernel_wrong = 0, naive_wrong = 0;
};

// Rays (origin, direction, expected t) through the object: counts the kernel's and the naive
// loop's wrong answers (a miss, or t off by more than 1e-5 relative).
Count run(const CsgNode& root, const RayColumns& rays, const std::vector<float>& expected) {
    const CsgSoA s = csg_table({make_csg(root)}, {0});
    Count c;
    for (std::size_t i = 0; i < rays.size(); i += kW) {
        const RayPacket<V> ray = rays.packet(i);
        const CsgHit<V> h = csg_first_crossing(s, 0, ray, ray.t_max);
        for (std::size_t l = 0; l < kW; ++l) {
            const float want = expected[i + l];
            const auto off = [&](bool found, float t) { return !found || std::fabs(t - want) > 1e-5f * std::fabs(want); };
            ++c.rays;
            c.kernel_wrong += off(simd::get(h.found, l), simd::get(h.t, l));
            const RayPacket<float> one{{rays.ox[i + l], rays.oy[i + l], rays.oz[i + l]},
                                       {rays.dx[i + l], rays.dy[i + l], rays.dz[i + l]}, 0.0f, test::kInf};
            float t = 0;
            const bool found = naive_first(s, root, one, t);
            c.naive_wrong += off(found, t);
        }
    }
    return c;
}

}  // namespace

TEST_CASE("T-CSG1: a union's shared face is never a hit, from outside or from inside") {
    using O = CsgNode::Op;
    const CsgNode pair = op(O::union_, {csg_box({-1, -1, -1}, {0, 1, 1}, kId), csg_box({0, -1, -1}, {1, 1, 1}, kId)});
    RayColumns rays;
    std::vector<float> want;
    for (int a = 0; a < 40; ++a)
        for (int b = 0; b < 40; ++b) {
            const float y = -0.95f + 1.9f * a / 39, z = -0.95f + 1.9f * b / 39;
            rays.push({-5, y, z}, {1, 0, 0});  // along x, through the shared face x = 0: enters at x = -1
            want.push_back(4);
            rays.push({-0.5f, y, z}, {1, 0, 0});  // from inside the first box: leaves at x = 1
            want.push_back(1.5f);
        }
    rays.pad();
    want.resize(rays.size(), want.back());
    const Count c = run(pair, rays, want);
    INFO(c.rays, " rays: kernel wrong ", c.kernel_wrong, ", naive wrong ", c.naive_wrong);
    CHECK(c.kernel_wrong == 0);
    CHECK(c.naive_wrong >= c.rays / 3);  // the rays from inside stop at x = 0
}

TEST_CASE("T-CSG1: a subtracted box sharing the front face opens a hole there; its inverse form agrees bit for bit") {
    using O = CsgNode::Op;
    const CsgNode block = csg_box({-1, -1, -1}, {1, 1, 1}, kId);
    const CsgNode bite = csg_box({-0.5, -0.5, -1}, {0.5, 0.5, 0}, kId);
    const CsgNode difference = op(O::difference, {block, bite});
    const CsgNode inverted = op(O::intersection, {block, op(O::complement, {bite})});
    RayColumns rays;
    std::vector<float> want;
    for (int a = 0; a < 60; ++a)
        for (int b = 0; b < 60; ++b) {
            const float x = -0.9f + 1.8f * a / 59, y = -0.9f + 1.8f * b / 59;
            if (std::fabs(std::fabs(x) - 0.5f) < 1e-3f || std::fabs(std::fabs(y) - 0.5f) < 1e-3f) continue;  // the hole's rim
            rays.push({x, y, -5}, {0, 0, 1});
            const bool in_hole = std::fabs(x) < 0.5f && std::fabs(y) < 0.5f;
            want.push_back(in_hole ? 5.0f : 4.0f);  // the hole's floor z = 0, else the front face z = -1
        }
    rays.pad();
    want.resize(rays.size(), want.back());
    const Count c = run(difference, rays, want);
    INFO(c.rays, " rays: kernel wrong ", c.kernel_wrong, ", naive wrong ", c.naive_wrong);
    CHECK(c.kernel_wrong == 0);
    CHECK(c.naive_wrong > 0);  // the hole's mouth: the block entered before the bite on the tie
    const CsgSoA a = csg_table({make_csg(difference)}, {0}), b = csg_table({make_csg(inverted)}, {0});
    int differ = 0;
    for (std::size_t i = 0; i < rays.size(); i += kW) {
        const RayPacket<V> ray = rays.packet(i);
        const CsgHit<V> ha = csg_first_crossing(a, 0, ray, ray.t_max), hb = csg_first_crossing(b, 0, ray, ray.t_max);
        for (std::size_t l = 0; l < kW; ++l) {
            const float ta = simd::get(ha.t, l), tb = simd::get(hb.t, l);
            differ += simd::get(ha.found, l) != simd::get(hb.found, l) || std::memcmp(&ta, &tb, sizeof ta) != 0 ||
                      simd::get(ha.sign, l) != simd::get(hb.sign, l);
        }
    }
    CHECK(differ == 0);
}
