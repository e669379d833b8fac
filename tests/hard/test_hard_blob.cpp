// SPDX-License-Identifier: Apache-2.0
// tests/hard/test_hard_blob.cpp — the blob's hard case (src/geometry/blob.hpp): a thin neck.
// Two components whose fields barely reach the threshold between them join in a neck about
// 2e-3 of the blob's size across. Rays across the neck cross the surface twice within that
// width: BlobKind's certified search finds the first crossing (against a long-double reference
// of the same stored field), where a ray marcher sampling the field's sign at 257 steps over the
// segment (step ~0.025) steps over the neck and sees nothing. For both fields, in simd::floatv
// packets, as the renderer runs them.
#include "src/geometry/blob.hpp"
#include "src/geometry/registry.hpp"
#include "tests/hard/hard_common.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace lanecast;
using namespace lanecast::hard;
using LD = long double;

namespace {

// F at x (object space = world space here) from the stored data of row 0, in long double.
LD field_at(const BlobSoA& s, LD x, LD y, LD z) {
    LD f = -LD(s.threshold[0]);
    for (std::size_t k = 0; k < s.component_total; ++k) {
        const LD dx = x - s.comp_x[k], dy = y - s.comp_y[k], dz = z - s.comp_z[k];
        const LD q = (dx * dx + dy * dy + dz * dz) * LD(s.comp_inv_r2[k]);
        if (s.field[0] == 1) f += LD(s.comp_strength[k]) * std::fmax(std::exp(-q) - LD(s.comp_floor[k]), LD(0));
        else if (q < 1) f += LD(s.comp_strength[k]) * (1 - q) * (1 - q);
    }
    return f;
}

// The first sign change of F along o + t d on [t0, t1]: 200,000 samples, then 100 bisections.
bool reference_first(const BlobSoA& s, const Vec3<float>& o, const Vec3<float>& d, LD t0, LD t1, int samples, LD& t_hit) {
    const auto at = [&](LD t) { return field_at(s, o.x + t * d.x, o.y + t * d.y, o.z + t * d.z); };
    LD prev_t = t0, prev = at(t0);
    for (int k = 1; k <= samples; ++k) {
        const LD t = t0 + (t1 - t0) * k / samples, v = at(t);
        if ((v > 0) != (prev > 0)) {
            LD lo = prev_t, hi = t;
            for (int it = 0; it < 100; ++it) {
                const LD mid = (lo + hi) / 2;
                ((at(mid) > 0) == (prev > 0) ? lo : hi) = mid;
            }
            t_hit = (lo + hi) / 2;
            return true;
        }
        prev_t = t, prev = v;
    }
    return false;
}

// Threshold at which the neck between two unit components at x = +-1 has radius `neck` (in the
// plane x = 0), for each field.
double neck_threshold(BlobFieldKind field, double radius, double neck) {
    const double q = (1 + neck * neck) / (radius * radius);
    if (field == BlobFieldKind::polynomial) return 2 * (1 - q) * (1 - q);
    // 2 (e^-q - c T) = T with c = kBlobCutoff: T = 2 e^-q / (1 + 2 c).
    return 2 * std::exp(-q) / (1 + 2 * kBlobCutoff);
}

void check_neck(BlobFieldKind field, double radius) {
    const double neck = 1e-3;
    const double threshold = neck_threshold(field, radius, neck);
    BlobSoA s = blob_table({make_blob(threshold, {{{-1, 0, 0}, radius, 1}, {{1, 0, 0}, radius, 1}}, Affine3::identity(), field)},
                           {0});
    RayColumns rays;
    const int n = 8 * int(kW);
    for (int k = 0; k < n; ++k) {  // across the neck along z, at y within +-0.6 of its radius
        const float y = float(neck * 0.6 * (2.0 * k / (n - 1) - 1));
        rays.push({0.0f, y, -4.0f}, {0.0f, 0.0f, 1.0f});
    }
    int found = 0, marcher_found = 0;
    double worst = 0;
    for (std::size_t i = 0; i < rays.size(); i += kW) {
        const RayPacket<V> ray = rays.packet(i);
        HitPacket<V> h = no_hit(ray);
        BlobKind::intersect(s, 0, kind_id<BlobKind>, ray, h);
        for (std::size_t l = 0; l < kW; ++l) {
            const Vec3<float> o{rays.ox[i + l], rays.oy[i + l], rays.oz[i + l]}, d{0, 0, 1};
            LD t_ref = 0, t_march = 0;
            REQUIRE(reference_first(s, o, d, 0, 8, 200000, t_ref));
            marcher_found += reference_first(s, o, d, 0, 8, 257, t_march);
            const float t = simd::get(h.t, l);
            if (simd::get(h.kind, l) == kind_id<BlobKind>) {
                ++found;
                worst = std::max(worst, double(std::fabs(LD(t) - t_ref)));
            }
        }
    }
    INFO("field ", int(field), ": found ", found, " of ", n, ", marcher ", marcher_found, ", worst |t - reference| ", worst);
    CHECK(found == n);
    CHECK(worst < 2e-5);          // the neck's chord is ~1e-3 long: t is good to 2% of it
    CHECK(marcher_found == 0);  // the naive method fails the case
}

}  // namespace

TEST_CASE("hard blob: a thin neck (polynomial field) is found where a 257-step marcher sees nothing") {
    check_neck(BlobFieldKind::polynomial, 1.6);
}

TEST_CASE("hard blob: a thin neck (exponential field) is found where a 257-step marcher sees nothing") {
    check_neck(BlobFieldKind::exponential, 1.0);
}
