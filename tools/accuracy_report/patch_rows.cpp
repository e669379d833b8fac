// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/patch_rows.cpp — the bicubic patch rows of the accuracy report: one patch
// intersected directly (PatchKind, the default) and tessellated to 1e-3, 1e-4 and 1e-5 of its
// size (the scene format's "method": "tessellated" with that "tolerance"), each compiled as a
// scene and traced through its BVH, so ns per test is a ray's whole cost against the patch:
//   uniform     rays from 4 to 6 away aimed at random points of the patch's box;
//   silhouette  rays along the tangent plane at a random point of the patch, lifted off it by
//               10^U[-6, -2] of its size to either side (two hits close together, or none).
// The patch is a wavy height patch, x = 3u, y = 3v (float-exact control points), so a ray's hits
// are the roots of one function of t, g(t) = z(t) - h(x(t) / 3, y(t) / 3). Oracle: g in long
// double from the same control points, marched in 20,000 steps, then bisected. Band: the oracle
// misses and |g| comes within 1e-5 of the patch's size along the march (a tangent rounding may
// decide either way).
#include "tools/accuracy_report/common.hpp"

#include "src/accel/traverse.hpp"
#include "src/geometry/patch.hpp"
#include "src/geometry/tessellate.hpp"

namespace lanecast::accuracy_report {

namespace {

constexpr float kWavyZ[16] = {0, 0.8f, -0.8f, 0, -0.6f, 2.4f, -1.6f, 0.5f, 0.7f, -1.9f, 2.2f, -0.4f, 0, -0.5f, 0.9f, 0.1f};

struct PatchSet {
    std::string name;
    Column3<float> o, d;
    std::size_t n = 0;
};

// h(u, v) in long double: the Bernstein form of the z control values.
LD patch_height(LD u, LD v) {
    const auto basis = [](LD x, LD (&b)[4]) {
        const LD y = 1 - x;
        b[0] = y * y * y, b[1] = 3 * x * y * y, b[2] = 3 * x * x * y, b[3] = x * x * x;
    };
    LD bu[4], bv[4];
    basis(u, bu), basis(v, bv);
    LD h = 0;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) h += bu[i] * bv[j] * LD(kWavyZ[4 * j + i]);
    return h;
}

PatchControlPoints wavy_points() {
    PatchControlPoints p;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) p[4 * j + i] = {double(i), double(j), double(kWavyZ[4 * j + i])};
    return p;
}

std::vector<PatchSet> patch_sets(std::size_t n) {
    const PatchControlPoints p = wavy_points();
    std::vector<PatchSet> sets(2);
    sets[0].name = "uniform", sets[1].name = "silhouette";
    Rng rng(0x9a7c);
    for (std::size_t i = 0; i < n; ++i) {
        {
            const Vec3<double> q{rng.uniform(0, 3), rng.uniform(0, 3), rng.uniform(-1.5, 1.5)};
            const Vec3<double> o = q + rng.unit() * rng.uniform(4, 6);
            sets[0].o.push(o), sets[0].d.push(unit_d(q - o));
        }
        {
            const double u = rng.uniform(0.05, 0.95), v = rng.uniform(0.05, 0.95);
            Vec3<double> su, sv;
            bezier_patch_partials(p, u, v, su, sv);
            const Vec3<double> nrm = cross(su, sv) * (1 / length(cross(su, sv)));
            const Vec3<double> d = perpendicular(nrm, rng);
            const double lift = (rng.uniform() < 0.5 ? -1 : 1) * std::pow(10.0, rng.uniform(-6, -2)) * 6.04;
            const Vec3<double> q = bezier_patch_point(p, u, v) + nrm * lift;
            sets[1].o.push(q - d * 4.0), sets[1].d.push(d);
        }
    }
    for (PatchSet& s : sets) s.n = n;
    return sets;
}

Reference patch_reference(const PatchSet& s) {
    Reference ref;
    const LD size = 6.04;  // the diagonal of the patch's box, [0, 3]^2 x [-1.9, 2.4]
    for (std::size_t i = 0; i < s.n; ++i) {
        const Vec3<LD> o = s.o.at(i), d = s.d.at(i);
        LD t0 = 0, t1 = 12;
        const LD oo[2] = {o.x, o.y}, dd[2] = {d.x, d.y};
        for (int a = 0; a < 2; ++a) {
            if (dd[a] == 0) {
                if (oo[a] < 0 || oo[a] > 3) t1 = -1;
                continue;
            }
            const LD ta = (0 - oo[a]) / dd[a], tb = (3 - oo[a]) / dd[a];
            t0 = std::fmax(t0, std::fmin(ta, tb)), t1 = std::fmin(t1, std::fmax(ta, tb));
        }
        const auto g = [&](LD t) {
            const LD x = std::fmin(std::fmax(o.x + t * d.x, LD(0)), LD(3)), y = std::fmin(std::fmax(o.y + t * d.y, LD(0)), LD(3));
            return o.z + t * d.z - patch_height(x / 3, y / 3);
        };
        bool hit = false, near = false;
        LD t = 0;
        if (t0 <= t1) {
            const int steps = 20000;
            LD prev_t = t0, prev = g(t0);
            for (int k = 1; k <= steps && !hit; ++k) {
                const LD tk = t0 + (t1 - t0) * k / steps, gk = g(tk);
                near = near || std::fabs(gk) <= LD(1e-5) * size;
                if ((gk > 0) != (prev > 0)) {
                    LD a = prev_t, b = tk;
                    for (int it = 0; it < 90; ++it) {
                        const LD m = (a + b) / 2;
                        ((g(m) > 0) == (prev > 0) ? a : b) = m;
                    }
                    hit = true, t = (a + b) / 2;
                }
                prev_t = tk, prev = gk;
            }
        }
        ref.in_band.push_back(!hit && near);
        ref.hit.push_back(hit);
        ref.t.push_back(t);
        ref.normal.push_back({0, 0, 1});
    }
    return ref;
}

// The patch as a compiled scene with its BVH: "direct", or tessellated to `tolerance`.
CompiledScene patch_scene(const char* method_fields) {
    const PatchControlPoints p = wavy_points();
    std::string points;
    for (std::size_t k = 0; k < 16; ++k)
        points += (k ? ", [" : "[") + std::to_string(p[k].x) + ", " + std::to_string(p[k].y) + ", " +
                  std::to_string(double(kWavyZ[k])) + "]";
    const std::string text = R"({"lanecast": 1, "camera": {"eye": [0, 0, -5], "target": [0, 0, 0]},
        "materials": {"m": {"color": [1, 1, 1]}}, "lights": [],
        "objects": [{"type": "bicubic_patch", "material": "m", )" +
                             std::string(method_fields) + R"(, "points": [)" + points + "]}]}";
    CompiledScene s = scene::compile(scene::parse_scene(text, "patch"));
    build_bvh_into(s);
    return s;
}

KernelResult run_patch(const PatchSet& s, const CompiledScene& scene, int repeats) {
    using V = simd::floatv;
    return run_packets(s.n, repeats, [&](std::size_t i, simd::mask_t<V>& found, V& t) {
        const RayPacket<V> ray{s.o.load<V>(i), s.d.load<V>(i), V(0.0f), V(std::numeric_limits<float>::infinity())};
        HitPacket<V> h = no_hit(ray);
        intersect_packet(*scene.bvh, scene.tables, ray, h);
        found = simd::to_float_mask(h.kind != simd::index_of<V>(kMissKind)), t = h.t;
    });
}

Vec3<double> no_normal(const PatchSet&, std::size_t, double) { return {0, 0, 1}; }

}  // namespace

// Normals are not compared (the direct kernel's are S_u x S_v, the mesh's interpolated): "n/a".
void patch_rows(bool quick, std::vector<Row>& rows) {
    const std::size_t first = rows.size();
    const std::size_t n = quick ? 512 : 4096;
    const int repeats = quick ? 1 : 5;
    const struct {
        const char* variant;
        const char* fields;
    } methods[] = {{"direct (default)", R"("method": "direct")"},
                   {"tessellated 1e-3", R"("method": "tessellated", "tolerance": 0.006)"},
                   {"tessellated 1e-4", R"("method": "tessellated", "tolerance": 0.0006)"},
                   {"tessellated 1e-5", R"("method": "tessellated", "tolerance": 0.00006)"}};
    std::vector<CompiledScene> scenes;
    for (const auto& m : methods) scenes.push_back(patch_scene(m.fields));
    for (const PatchSet& s : patch_sets(n)) {
        const Reference ref = patch_reference(s);
        for (std::size_t k = 0; k < scenes.size(); ++k)
            rows.push_back(measure("patch", methods[k].variant, "float x8", s, ref, run_patch(s, scenes[k], repeats), no_normal));
    }
    for (std::size_t i = first; i < rows.size(); ++i) rows[i].max_normal_rad = -1;
}

}  // namespace lanecast::accuracy_report
