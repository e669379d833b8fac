// SPDX-License-Identifier: Apache-2.0
// tests/test_patch.cpp — bicubic patches intersected directly (src/geometry/patch.hpp,
// patch_build.cpp): the build's rows tile the patch and bound it, and their cone certificate
// holds; a planar patch is hit on its plane with its normal and missed outside its edges; a wavy
// height patch (x = u, y = v, so a ray's hits are the roots of one function of t) against a
// double oracle that samples that function densely and bisects, from every side and grazing; the
// normals are S_u x S_v; a transformed patch is the patch of the transformed points; the scene
// format's methods; SIMD == scalar bit for bit.
#include "src/geometry/patch.hpp"
#include "src/geometry/registry.hpp"
#include "src/geometry/tessellate.hpp"
#include "src/scene/compile.hpp"
#include "src/scene/load_scene.hpp"
#include "src/scene/scene_error.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;

namespace {

constexpr std::int32_t kKind = kind_id<PatchKind>;

PatchSoA table_of_rows(const std::vector<PatchSoA::Row>& rows) {
    PatchSoA t;
    t.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) t.set(i, rows[i], 0);
    return t;
}

// A height patch: x = u, y = v (control points at i / 3, j / 3), z the Bernstein form of `z`.
PatchControlPoints height_patch(const double (&z)[16]) {
    PatchControlPoints p;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) p[4 * j + i] = {i / 3.0, j / 3.0, z[4 * j + i]};
    return p;
}
// Waves and a tall bump: rays meet it up to six times (about 200 rows).
const double kWavy[16] = {0, 0.8, -0.8, 0, -0.6, 2.4, -1.6, 0.5, 0.7, -1.9, 2.2, -0.4, 0, -0.5, 0.9, 0.1};
// A lopsided dome (a few tens of rows), for the tests that trace 10^5 rays through every row.
const double kDome[16] = {0, 0.3, 0.3, 0, 0.3, 1.2, 0.9, 0.3, 0.3, 0.8, 1.4, 0.3, 0, 0.3, 0.2, 0.1};

// The height of the patch at (x, y) in double.
double height(const PatchControlPoints& p, double x, double y) { return bezier_patch_point(p, x, y).z; }

// The first root of g(t) = o_z + t d_z - h(o_x + t d_x, o_y + t d_y) with (x, y) in the unit
// square and t in [t0, t1]: 40,000 samples, then 80 bisection steps.
bool oracle_first(const PatchControlPoints& p, const Vec3<double>& o, const Vec3<double>& d, double t0, double t1,
                  double& t_hit) {
    // The part of [t0, t1] over the unit square.
    for (int axis = 0; axis < 2; ++axis) {
        const double oa = axis == 0 ? o.x : o.y, da = axis == 0 ? d.x : d.y;
        if (da == 0) {
            if (oa < 0 || oa > 1) return false;
            continue;
        }
        const double a = (0 - oa) / da, b = (1 - oa) / da;
        t0 = std::max(t0, std::min(a, b)), t1 = std::min(t1, std::max(a, b));
    }
    if (!(t0 < t1)) return false;
    const auto g = [&](double t) {
        const Vec3<double> q = o + d * t;
        return q.z - height(p, std::clamp(q.x, 0.0, 1.0), std::clamp(q.y, 0.0, 1.0));
    };
    const int n = 40000;
    double prev_t = t0, prev = g(t0);
    for (int k = 1; k <= n; ++k) {
        const double t = t0 + (t1 - t0) * k / n, v = g(t);
        if ((v > 0) != (prev > 0)) {
            double lo = prev_t, hi = t;
            for (int it = 0; it < 80; ++it) {
                const double m = (lo + hi) / 2;
                ((g(m) > 0) == (prev > 0) ? lo : hi) = m;
            }
            t_hit = (lo + hi) / 2;
            return true;
        }
        prev_t = t, prev = v;
    }
    return false;
}

// Every row of the table, as the BVH's leaves would run them.
template <class V>
PatchHit<V> first_of_rows(const PatchSoA& s, const RayPacket<V>& ray) {
    HitPacket<V> h = no_hit(ray);
    for (std::size_t i = 0; i < s.count; ++i) PatchKind::intersect(s, i, kKind, ray, h);
    return {h.kind == simd::index_of<V>(kKind), h.t, h.u, h.v};
}

RayTarget surface_target(const PatchControlPoints& p) {
    Vec3<float> lo{1e30f, 1e30f, 1e30f}, hi{-1e30f, -1e30f, -1e30f};
    for (const auto& q : p) {
        lo = {std::min(lo.x, float(q.x)), std::min(lo.y, float(q.y)), std::min(lo.z, float(q.z))};
        hi = {std::max(hi.x, float(q.x)), std::max(hi.y, float(q.y)), std::max(hi.z, float(q.z))};
    }
    return RayTarget{(lo + hi) * 0.5f, 0.5f * length(hi - lo), [p](Rng& rng) {
                         const Vec3<double> q = bezier_patch_point(p, rng.uniform(), rng.uniform());
                         return Vec3<float>{float(q.x), float(q.y), float(q.z)};
                     }};
}

}  // namespace

TEST_CASE("patch rows: they tile the patch, their boxes hold it, and their cone certifies what it claims") {
    const PatchControlPoints p = height_patch(kWavy);
    const std::vector<PatchSoA::Row> rows = patch_rows(p, Affine3{});
    REQUIRE(rows.size() > 4);
    CHECK(rows.size() <= (std::size_t{1} << kPatchBuildSplits));
    double area = 0;
    Rng rng(11);
    for (const PatchSoA::Row& r : rows) {
        area += double(r.du) * r.dv;
        for (int k = 0; k < 200; ++k) {
            const double u = r.u0 + r.du * rng.uniform(), v = r.v0 + r.dv * rng.uniform();
            const Vec3<double> q = bezier_patch_point(p, u, v);
            CHECK(q.x >= r.bounds.lo.x);
            CHECK(q.x <= r.bounds.hi.x);
            CHECK(q.z >= r.bounds.lo.z);
            CHECK(q.z <= r.bounds.hi.z);
        }
        if (r.cone_sin >= 1) continue;
        // A direction the cone certifies: every cross product of hodograph vectors (of the row's
        // own points) has one sign along it.
        for (int k = 0; k < 50; ++k) {
            Vec3<double> d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
            d = d * (1 / length(d));
            const Vec3<double> axis{r.cone_axis.x, r.cone_axis.y, r.cone_axis.z};
            if (!(std::fabs(dot(axis, d)) > r.cone_sin)) continue;
            int positive = 0, negative = 0;
            const auto pt = [&](int i, int j) {
                const auto& q = r.points[4 * j + i];
                return Vec3<double>{q.x, q.y, q.z};
            };
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 3; ++i)
                    for (int l = 0; l < 3; ++l)
                        for (int m = 0; m < 4; ++m) {
                            const double s = dot(d, cross(pt(i + 1, j) - pt(i, j), pt(m, l + 1) - pt(m, l)));
                            positive += s > 0, negative += s < 0;
                        }
            CHECK((positive == 0 || negative == 0));
        }
    }
    CHECK(area == doctest::Approx(1.0).epsilon(1e-12));
}

TEST_CASE("patch: a planar patch is hit on its plane with its normal, and missed past its edges") {
    // The plane z = 0.3 x - 0.2 y + 1 over x = u, y = v, unevenly parametrised along u.
    PatchControlPoints p;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double x = std::pow(i / 3.0, 1.3), y = j / 3.0;
            p[4 * j + i] = {x, y, 0.3 * x - 0.2 * y + 1};
        }
    const PatchSoA s = table_of_rows(patch_rows(p, Affine3{}));
    const Vec3<double> n = Vec3<double>{-0.3, 0.2, 1} * (1 / std::sqrt(1.13));
    int hits = 0, misses = 0;
    for (double x = -0.2; x <= 1.2; x += 0.05)
        for (double y = -0.2; y <= 1.2; y += 0.05) {
            const RayPacket<float> ray{{float(x), float(y), 5.0f}, {0.01f, -0.02f, -1.0f}, 0.0f, kInf};
            const PatchHit<float> h = first_of_rows(s, ray);
            const double t_plane = (5 - (0.3 * x - 0.2 * y + 1)) / (1 + 0.3 * 0.01 + 0.2 * 0.02);
            const double hx = x + 0.01 * t_plane, hy = y - 0.02 * t_plane;
            const bool inside = hx > 1e-4 && hx < 1 - 1e-4 && hy > 1e-4 && hy < 1 - 1e-4;
            const bool outside = hx < -1e-4 || hx > 1 + 1e-4 || hy < -1e-4 || hy > 1 + 1e-4;
            if (inside) {
                CHECK(h.found);
                if (!h.found) continue;
                ++hits;
                CHECK(std::fabs(h.t - t_plane) <= 1e-5);
                HitPacket<float> hp = no_hit(ray);
                for (std::size_t i = 0; i < s.count; ++i) PatchKind::intersect(s, i, kKind, ray, hp);
                const Vec3<float> nf = PatchKind::normal<float>(s, hp.prim, ray.org + ray.dir * hp.t, hp.u, hp.v);
                CHECK(std::fabs(dot(Vec3<double>{nf.x, nf.y, nf.z}, n)) >= 1 - 1e-6);
            } else if (outside) {
                CHECK_FALSE(h.found);
                ++misses;
            }
        }
    CHECK(hits > 300);
    CHECK(misses > 100);
}

TEST_CASE("patch: a wavy height patch's first hits match a double oracle, from every side and grazing") {
    const PatchControlPoints p = height_patch(kWavy);
    const PatchSoA s = table_of_rows(patch_rows(p, Affine3{}));
    Rng rng(5);
    int checked = 0, hits = 0, grazing = 0, bad = 0;
    for (int k = 0; k < 4000; ++k) {
        // Rays through a point near the surface (above or below it by up to 2e-3 for a third of
        // them: grazing chords), from anywhere around.
        const double u = rng.uniform(), v = rng.uniform();
        const bool graze = k % 3 == 0;
        const double lift = graze ? rng.uniform(-2e-3f, 2e-3f) : rng.uniform(-0.5f, 0.5f);
        const Vec3<double> through{u, v, height(p, u, v) + lift};
        Vec3<double> d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
        if (graze) {  // along the surface: the tangent plane's direction
            Vec3<double> su, sv;
            bezier_patch_partials(p, u, v, su, sv);
            const Vec3<double> nrm = cross(su, sv);
            d = d - nrm * (dot(d, nrm) / dot(nrm, nrm));
        }
        if (!(length(d) > 1e-3)) continue;
        d = d * (1 / length(d));
        const Vec3<double> o = through - d * 4.0;
        const Vec3<float> of{float(o.x), float(o.y), float(o.z)}, df{float(d.x), float(d.y), float(d.z)};
        const RayPacket<float> ray{of, df, 0.0f, kInf};
        const PatchHit<float> h = first_of_rows(s, ray);
        double t_ref = 0;
        const bool ref = oracle_first(p, {of.x, of.y, of.z}, {df.x, df.y, df.z}, 0, 10, t_ref);
        ++checked;
        grazing += graze;
        // Roots closer than the oracle's sampling or the float data resolve are not told apart:
        // only disagreements beyond 1e-4 count.
        if (ref != h.found) {
            // A miss or a hit where the oracle's function only touches zero within 1e-4.
            const double t_probe = ref ? t_ref : double(h.t);
            const Vec3<double> q = Vec3<double>{of.x, of.y, of.z} + Vec3<double>{df.x, df.y, df.z} * t_probe;
            const bool touch = std::fabs(q.z - height(p, std::clamp(q.x, 0.0, 1.0), std::clamp(q.y, 0.0, 1.0))) < 1e-4 ||
                               q.x < 1e-4 || q.x > 1 - 1e-4 || q.y < 1e-4 || q.y > 1 - 1e-4;
            if (!touch) {
                ++bad;
                INFO("ray " << k << " ref " << ref << " t_ref " << t_ref << " found " << h.found << " t " << h.t);
                CHECK(touch);
            }
            continue;
        }
        if (!ref) continue;
        ++hits;
        if (std::fabs(double(h.t) - t_ref) > 1e-4) {
            ++bad;
            INFO("ray " << k << " t_ref " << t_ref << " t " << h.t);
            CHECK(std::fabs(double(h.t) - t_ref) <= 1e-4);
        }
    }
    MESSAGE("checked " << checked << " rays (" << grazing << " grazing), " << hits << " hits, " << bad << " wrong");
    CHECK(hits > 1500);
    CHECK(bad == 0);
}

TEST_CASE("patch: normals are S_u x S_v, and a transformed patch is the patch of the transformed points") {
    const PatchControlPoints p = height_patch(kWavy);
    const Affine3 m = then(then(Affine3::scale({1.5, 0.7, 1.2}), Affine3::rotate({0.3, 1, 0.2}, 40)),
                           Affine3::translate({1, -2, 0.5}));
    PatchControlPoints placed;
    for (std::size_t k = 0; k < 16; ++k) placed[k] = m.point(p[k]);
    const PatchSoA s = table_of_rows(patch_rows(p, m));
    Rng rng(9);
    int checked = 0;
    for (int k = 0; k < 500; ++k) {
        const double u = 0.05 + 0.9 * rng.uniform(), v = 0.05 + 0.9 * rng.uniform();
        const Vec3<double> q = bezier_patch_point(placed, u, v);
        Vec3<double> su, sv;
        bezier_patch_partials(placed, u, v, su, sv);
        Vec3<double> n = cross(su, sv);
        n = n * (1 / length(n));
        // A ray along -n from above the point: its first hit is the point (or a nearer fold).
        const Vec3<double> o = q + n * 0.05;
        const RayPacket<float> ray{{float(o.x), float(o.y), float(o.z)}, {float(-n.x), float(-n.y), float(-n.z)}, 0.0f, kInf};
        HitPacket<float> h = no_hit(ray);
        for (std::size_t i = 0; i < s.count; ++i) PatchKind::intersect(s, i, kKind, ray, h);
        REQUIRE(h.kind == kKind);
        if (std::fabs(h.t - 0.05) > 1e-4) continue;  // a fold of the surface lies between
        ++checked;
        const Vec3<float> nf = PatchKind::normal<float>(s, h.prim, ray.org + ray.dir * h.t, h.u, h.v);
        CHECK(dot(Vec3<double>{nf.x, nf.y, nf.z}, n) >= 1 - 1e-4);
        // The hit's (u, v) are the patch's.
        CHECK(std::fabs(h.u - u) <= 1e-4);
        CHECK(std::fabs(h.v - v) <= 1e-4);
    }
    CHECK(checked > 400);
}

TEST_CASE("patch: SIMD equals scalar bit for bit, hits, occlusion and normals") {
    const PatchControlPoints p = height_patch(kDome);
    const PatchSoA s = table_of_rows(patch_rows(p, Affine3::rotate({1, 0.4, 0}, 30)));
    PatchControlPoints placed;
    for (std::size_t k = 0; k < 16; ++k) placed[k] = Affine3::rotate({1, 0.4, 0}, 30).point(p[k]);
    const RayTarget target = surface_target(placed);
    const auto kernel = [&](const auto& ray, auto& hit, std::size_t) {
        for (std::size_t i = 0; i < s.count; ++i) PatchKind::intersect(s, i, kKind, ray, hit);
    };
    const auto occluded = [&](const auto& ray, std::size_t) {
        auto m = PatchKind::occluded(s, 0, ray);
        for (std::size_t i = 1; i < s.count; ++i) m = m || PatchKind::occluded(s, i, ray);
        return m;
    };
    check_packets_match_scalar(target, {21, 22}, kKind, kernel, occluded, 5000);
    check_occlusion_and_normals(target, 23, kKind, kernel, occluded,
                                [&](const auto& pt, const auto& prim, const auto& u, const auto& v) {
                                    return PatchKind::normal(s, prim, pt, u, v);
                                });
}

namespace {
const char* kPatchPoints =
    R"([[0,0,0],[1,0,0.5],[2,0,0.5],[3,0,0],[0,1,0.5],[1,1,1.5],[2,1,1.5],[3,1,0.5],)"
    R"([0,2,0.5],[1,2,1.5],[2,2,1.5],[3,2,0.5],[0,3,0],[1,3,0.5],[2,3,0.5],[3,3,0]])";
CompiledScene patch_scene(const std::string& extra) {
    const std::string text = R"({"lanecast": 1, "camera": {"eye": [1.5, 1.5, 8], "target": [1.5, 1.5, 0]},
        "materials": {"m": {"color": [0.5, 0.5, 0.5]}}, "lights": [{"type": "point", "position": [0, 5, 5]}],
        "objects": [{"type": "bicubic_patch", "material": "m", "points": )" +
                             std::string(kPatchPoints) + extra + "}]}";
    return scene::compile(scene::parse_scene(text, "patch.json"));
}
}  // namespace

TEST_CASE("bicubic_patch: direct by default, tessellated on request or when a tessellation key is given") {
    const CompiledScene direct = patch_scene("");
    CHECK(table_of<PatchKind>(direct.tables).count > 0);
    CHECK(table_of<TriangleKind>(direct.tables).count == 0);
    const CompiledScene named = patch_scene(R"(, "method": "direct")");
    CHECK(table_of<PatchKind>(named.tables).count == table_of<PatchKind>(direct.tables).count);
    for (const char* extra : {R"(, "method": "tessellated")", R"(, "subdivisions": [4, 4])", R"(, "tolerance": 0.01)",
                              R"(, "smooth": false)"}) {
        INFO(extra);
        const CompiledScene t = patch_scene(extra);
        CHECK(table_of<PatchKind>(t.tables).count == 0);
        CHECK(table_of<TriangleKind>(t.tables).count > 0);
    }
    for (const char* extra : {R"(, "method": "direct", "subdivisions": [4, 4])", R"(, "method": "exact")"}) {
        INFO(extra);
        CHECK_THROWS_AS(patch_scene(extra), scene::SceneError);
    }
}
