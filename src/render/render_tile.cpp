// src/render/render_tile.cpp — the tile integrator, instantiated for float and simd::floatv.
#include "src/render/render_tile.hpp"

#include "src/render/camera.hpp"
#include "src/render/spawn.hpp"
#include "src/render/surface.hpp"
#include "src/render/trace.hpp"
#include "src/shading/lights.hpp"
#include "src/shading/phong.hpp"

namespace lanecast {

const char* backend_name(Backend b) noexcept { return b == Backend::simd ? "simd" : "scalar"; }

namespace {

template <class... Columns>
void size_columns(std::size_t n, Columns&... c) {
    (c.resize(n), ...);
}

template <class V>
Vec3<V> load3(const AlignedVector<float>& x, const AlignedVector<float>& y, const AlignedVector<float>& z,
              std::size_t i) noexcept {
    return {simd::load<V>(&x[i]), simd::load<V>(&y[i]), simd::load<V>(&z[i])};
}
template <class V>
void store3(AlignedVector<float>& x, AlignedVector<float>& y, AlignedVector<float>& z, std::size_t i,
            const Vec3<V>& v) noexcept {
    simd::store<V>(&x[i], v.x);
    simd::store<V>(&y[i], v.y);
    simd::store<V>(&z[i], v.z);
}

// Lanes the light sends something to (outside a spot's cone it sends nothing: no shadow ray).
template <class V>
simd::mask_t<V> reaches(const LightSample<V>& ls) noexcept {
    return (ls.radiance.x > V(0)) || (ls.radiance.y > V(0)) || (ls.radiance.z > V(0));
}

// Zero where not finite: NaN or Inf never reach the image.
template <class V>
V finite_or_zero(const V& x) noexcept {
    return simd::select(simd::is_finite(x), x, V(0));
}

template <class V>
void render_tile_lanes(const CompiledScene& scene, const Tile& tile, Framebuffer& fb, TileScratch& s,
                       RayCounts& counts) {
    constexpr std::size_t w = simd::width_v<V>;
    const CameraBasis cam = make_camera(scene.camera, scene.width, scene.height);
    generate_primary_rays(cam, tile.x0, tile.y0, tile.width, tile.height, s.rays);
    const std::size_t n = s.rays.count;
    const std::size_t np = simd::is_simd_v<V> ? s.rays.padded() : n;
    counts.primary += n;

    s.hits.resize(n);
    trace_closest<V>(scene, s.rays, s.hits);

    const std::size_t padded = s.rays.padded();
    size_columns(padded, s.pos_x, s.pos_y, s.pos_z, s.nrm_x, s.nrm_y, s.nrm_z, s.color_r, s.color_g, s.color_b,
                 s.material);
    const bool any_ambient = scene.effects.has(Effect::ambient);
    bool any_hit = false;
    for (std::size_t i = 0; i < np; i += w) {
        const RayPacket<V> ray = load_rays<V>(s.rays, i);
        const HitPacket<V> hit = load_hits<V>(s.hits, i);
        const SurfacePacket<V> surf = surface_at(scene.tables, ray, hit);
        store3(s.pos_x, s.pos_y, s.pos_z, i, surf.position);
        store3(s.nrm_x, s.nrm_y, s.nrm_z, i, surf.normal);
        simd::store_index<V>(&s.material[i], surf.material);
        Vec3<V> color(V(0), V(0), V(0));
        if (any_ambient) color = phong_ambient(scene.lights.ambient, gather_material<V>(scene.materials, surf.material));
        store3(s.color_r, s.color_g, s.color_b, i, color);
        any_hit = any_hit || simd::any(hit_lanes(hit));
    }

    if (any_hit && scene.effects.has(Effect::diffuse)) {
        const V rel(scene.shadow_offset);
        for (const Light& light : scene.lights.lights) {
            const bool shadows = light.casts_shadows && scene.effects.has(Effect::shadows);
            if (shadows) {
                s.shadow_rays.resize(n);
                std::uint64_t active = 0;
                for (std::size_t i = 0; i < np; i += w) {
                    const RayPacket<V> ray = load_rays<V>(s.rays, i);
                    const HitPacket<V> hit = load_hits<V>(s.hits, i);
                    const Vec3<V> p = load3<V>(s.pos_x, s.pos_y, s.pos_z, i);
                    const Vec3<V> nrm = load3<V>(s.nrm_x, s.nrm_y, s.nrm_z, i);
                    const LightSample<V> ls = sample_light(light, p);
                    const simd::mask_t<V> lit = hit_lanes(hit) && (dot(nrm, ls.dir) > V(0)) && reaches(ls);
                    const Vec3<V> org = offset_origin(scene.accuracy.offset, p, nrm, ray.org, hit.t, rel);
                    const RayPacket<V> shadow{org, ls.dir, simd::select(lit, V(0), V(1)),
                                              simd::select(lit, ls.distance, V(0))};
                    simd::store<V>(&s.shadow_rays.org_x[i], shadow.org.x);
                    simd::store<V>(&s.shadow_rays.org_y[i], shadow.org.y);
                    simd::store<V>(&s.shadow_rays.org_z[i], shadow.org.z);
                    simd::store<V>(&s.shadow_rays.dir_x[i], shadow.dir.x);
                    simd::store<V>(&s.shadow_rays.dir_y[i], shadow.dir.y);
                    simd::store<V>(&s.shadow_rays.dir_z[i], shadow.dir.z);
                    simd::store<V>(&s.shadow_rays.t_min[i], shadow.t_min);
                    simd::store<V>(&s.shadow_rays.t_max[i], shadow.t_max);
                    active += static_cast<std::uint64_t>(simd::count(lit));
                }
                counts.shadow += active;
                s.occluded.assign(padded, 0);
                if (active > 0) trace_occluded<V>(scene, s.shadow_rays, s.occluded);
            }
            for (std::size_t i = 0; i < np; i += w) {
                const RayPacket<V> ray = load_rays<V>(s.rays, i);
                const HitPacket<V> hit = load_hits<V>(s.hits, i);
                const simd::mask_t<V> hit_mask = hit_lanes(hit);
                if (simd::none(hit_mask)) continue;
                const Vec3<V> p = load3<V>(s.pos_x, s.pos_y, s.pos_z, i);
                const Vec3<V> nrm = load3<V>(s.nrm_x, s.nrm_y, s.nrm_z, i);
                const LightSample<V> ls = sample_light(light, p);
                simd::mask_t<V> lit = hit_mask && (dot(nrm, ls.dir) > V(0)) && reaches(ls);
                if (shadows) lit = lit && !simd::to_float_mask(simd::load_index<V>(&s.occluded[i]) != simd::index_of<V>(0));
                if (simd::none(lit)) continue;
                const MaterialPacket<V> mat = gather_material<V>(scene.materials, simd::load_index<V>(&s.material[i]));
                const Vec3<V> to_eye = -ray.dir;
                const Vec3<V> f = mul(phong_light(nrm, ls.dir, to_eye, mat), ls.radiance);
                const Vec3<V> c = load3<V>(s.color_r, s.color_g, s.color_b, i);
                store3(s.color_r, s.color_g, s.color_b, i, select(lit, c + f, c));
            }
        }
    }

    // Pixels: background where the primary ray missed; primary depth for the checksum.
    const Vec3<V> background(V(scene.background.x), V(scene.background.y), V(scene.background.z));
    for (std::size_t i = 0; i < n; i += w) {
        const HitPacket<V> hit = load_hits<V>(s.hits, i);
        const simd::mask_t<V> hit_mask = hit_lanes(hit);
        const Vec3<V> c = select(hit_mask, load3<V>(s.color_r, s.color_g, s.color_b, i), background);
        store3(s.color_r, s.color_g, s.color_b, i, Vec3<V>(finite_or_zero(c.x), finite_or_zero(c.y), finite_or_zero(c.z)));
    }
    for (std::size_t k = 0; k < n; ++k) {
        const int x = tile.x0 + static_cast<int>(k % static_cast<std::size_t>(tile.width));
        const int y = tile.y0 + static_cast<int>(k / static_cast<std::size_t>(tile.width));
        const std::size_t pixel = static_cast<std::size_t>(y) * static_cast<std::size_t>(fb.width) + static_cast<std::size_t>(x);
        fb.rgb[3 * pixel + 0] = s.color_r[k];
        fb.rgb[3 * pixel + 1] = s.color_g[k];
        fb.rgb[3 * pixel + 2] = s.color_b[k];
        const bool hit = s.hits.is_hit(k);
        fb.hit[pixel] = hit ? 1 : 0;
        fb.depth[pixel] = hit ? s.hits.t[k] : 0.0f;
    }
}

}  // namespace

void render_tile(const CompiledScene& scene, Backend backend, const Tile& tile, Framebuffer& fb, TileScratch& scratch,
                 RayCounts& rays) {
    if (backend == Backend::simd)
        render_tile_lanes<simd::floatv>(scene, tile, fb, scratch, rays);
    else
        render_tile_lanes<float>(scene, tile, fb, scratch, rays);
}

}  // namespace lanecast
