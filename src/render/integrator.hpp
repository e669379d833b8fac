// SPDX-License-Identifier: Apache-2.0
// src/render/integrator.hpp — the tile integrator: ray streams traced and shaded generation by
// generation, a template over the lane type V and the effect features F
// (src/render/integrator_features.hpp); included only through src/render/tile_pixels.hpp by the
// TUs that instantiate it.
//
// Specialisation (bench/compiled_out.sh and bench/effect_costs.sh measure it): the
// expensive effects are template features — specular (power() per lane and light), area_lights
// (N shadow-ray passes per light, hashed sample offsets) and secondary rays (a second
// generation of streams, surface facing, Snell). The cheap ones (attenuation, emission, visible
// emitters, anti-aliasing) are uniform branches inside instantiations with kNonLocal, and folded
// away entirely without it, so a local-only scene runs the machine code of a build with them
// compiled out (one TU per instantiation group keeps it so; bench/compiled_out.sh checks it).
// Spot soft edges are a uniform branch per light (part of spot_cones, a local effect).
//
// Whitted ray tracing (Whitted 1980; see src/shading/secondary.hpp) over streams: a generation
// of rays is traced and shaded as SoA packets; every lane with reflectivity or transparency adds
// a child ray to the next stream (compacted, so packets of the next generation are full), which
// carries the accumulator slot of its pixel sample and its throughput (w kr or w kt). Radiance
// I = (1 - kt) local + kr R + T_c T is thus summed per slot, generation by generation, in ray
// order: the same order in both backends (T_c: the transmitted colour, transmit + filter *
// color; Beer-Lambert absorption multiplies a ray whose segment ends on a back face). Adaptive
// depth (Hall & Greenberg 1983; POV-Ray's adc_bailout): a child whose weight's largest component
// is below the scene's min_weight is not traced (RayCounts::pruned counts it) as long as the
// weight left out of its pixel sample stays within min_weight, so no sample loses more than
// min_weight of the light its rays bring back, however many faint branches its tree has. Shadow rays pass
// transparent surfaces multiplied by their transmitted colour (light_through_glass.hpp).
// A tile's pixels and anti-aliasing: src/render/tile_pixels.hpp; camera streams:
// src/render/streams.hpp; random numbers: sampling.hpp.
#pragma once

#include "src/render/integrator_features.hpp"

#include "src/render/camera.hpp"
#include "src/render/emitters.hpp"
#include "src/render/interfaces.hpp"
#include "src/render/light_through_glass.hpp"
#include "src/render/spawn.hpp"
#include "src/render/streams.hpp"
#include "src/render/surface.hpp"
#include "src/render/trace.hpp"
#include "src/shading/lights.hpp"
#include "src/shading/phong.hpp"
#include "src/shading/secondary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace lanecast::integrator {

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

template <class V, unsigned F>
class TileIntegrator {
    static constexpr std::size_t w = simd::width_v<V>;
    static constexpr bool kWithSpecular = (F & kSpecular) != 0;
    static constexpr bool kWithArea = (F & kArea) != 0;
    static constexpr bool kWithSecondary = (F & kSecondary) != 0;
    static constexpr bool kWithNonLocal = (F & kNonLocal) != 0;

public:
    TileIntegrator(const CompiledScene& scene, const LightTable& lights, TileScratch& s, RayCounts& counts)
        : sc_(scene), casters_(scene.shadow_casters ? *scene.shadow_casters : scene), lights_(lights), s_(s),
          counts_(counts) {}

    // Traces and shades stream 0 and (with secondary rays) its descendants; the radiance of
    // every ray, times its weight, lands in acc[slot]. Slots of camera rays must be distinct.
    void shade_all(std::size_t slots) {
        size_columns(padded_size(slots), s_.acc_r, s_.acc_g, s_.acc_b);
        if constexpr (kWithSecondary) s_.pruned_weight.assign(padded_size(slots), 0.0f);
        // Generation 0 stays in streams[0] (its hits give the primary checksum); later ones
        // alternate between streams[1] and streams[2].
        int cur = 0;
        for (int depth = 0;; ++depth) {
            RayStream& st = s_.streams[cur];
            const int nxt = cur == 1 ? 2 : 1;
            RayStream& next = s_.streams[nxt];
            const bool more = kWithSecondary && depth < sc_.max_depth;
            const bool spawned = shade_stream(st, depth, more ? &next : nullptr);
            if (!spawned || next.rays.count == 0) break;
            cur = nxt;
        }
    }

private:
    // The plan's effects, restricted to this build's (a constant false folds the branch away).
    bool on(Effect e) const noexcept {
        const bool built = kWithNonLocal ? effect_built(e) : (kLocalEffectBits & static_cast<std::uint32_t>(e)) != 0;
        return built && sc_.effects.has(e);
    }

    // One generation. Returns true if it wrote a next stream.
    bool shade_stream(RayStream& st, int depth, RayStream* next) {
        RaySoA& rays = st.rays;
        HitSoA& hits = st.hits;
        const std::size_t n = rays.count;
        const std::size_t np = simd::is_simd_v<V> ? rays.padded() : n;
        hits.resize(n);
        trace_closest<V>(sc_, rays, hits);
        if (kWithSecondary && on(Effect::refraction) && sc_.accuracy.interfaces == InterfaceMethod::merged)
            counts_.interface_probe += meet_interfaces<V>(sc_, st, s_.interfaces, s_.ior_from);

        const std::size_t padded = rays.padded();
        size_columns(padded, s_.pos_x, s_.pos_y, s_.pos_z, s_.nrm_x, s_.nrm_y, s_.nrm_z, s_.color_r, s_.color_g,
                     s_.color_b, s_.material, s_.glow);
        // Emitters in front of the closest surface: the lane becomes a miss that sees the glow
        // (color_* holds the emitter's colour there, see the contribution pass).
        const bool emitters = on(Effect::visible_lights);
        const bool any_ambient = on(Effect::ambient);
        const bool any_emission = on(Effect::emissive_materials);
        const bool glass = kWithSecondary && on(Effect::refraction);
        if (glass) s_.front.resize(padded);
        bool any_hit = false;
        for (std::size_t i = 0; i < np; i += w) {
            const RayPacket<V> ray = load_rays<V>(rays, i);
            HitPacket<V> hit = load_hits<V>(hits, i);
            Vec3<V> glow(V(0), V(0), V(0));
            simd::mask_t<V> on_emitter = simd::mask_of<V>(false);
            if (emitters) {
                V nearest = simd::select(hit_lanes(hit), hit.t, V(std::numeric_limits<float>::infinity()));
                for (const Light& light : lights_.lights) {
                    if (!light.visible) continue;
                    const V t = emitter_distance(light, ray);
                    const simd::mask_t<V> closer = t < nearest;
                    nearest = simd::select(closer, t, nearest);
                    on_emitter = on_emitter || closer;
                    glow = select(closer, Vec3<V>(V(light.glow.x), V(light.glow.y), V(light.glow.z)), glow);
                }
                if (simd::any(on_emitter)) {
                    hit.kind = simd::select(on_emitter, simd::index_of<V>(kMissKind), hit.kind);
                    hit.prim = simd::select(on_emitter, simd::index_of<V>(0), hit.prim);
                    store_hits<V>(hits, i, hit);
                }
            }
            simd::mask_t<V> front;
            const SurfacePacket<V> surf = surface_at(sc_.tables, ray, hit, &front);
            store3(s_.pos_x, s_.pos_y, s_.pos_z, i, surf.position);
            store3(s_.nrm_x, s_.nrm_y, s_.nrm_z, i, surf.normal);
            simd::store_index<V>(&s_.material[i], surf.material);
            if (glass)
                simd::store_index<V>(&s_.front[i], simd::select(front, simd::index_of<V>(1), simd::index_of<V>(0)));
            Vec3<V> color(V(0), V(0), V(0));
            if (any_ambient || any_emission) {
                const MaterialPacket<V> mat = gather_material<V>(sc_.materials, surf.material);
                if (any_ambient) color = phong_ambient(lights_.ambient, mat);
                if (any_emission) {
                    const MaterialSoA& m = sc_.materials;
                    color = color + Vec3<V>(simd::gather<V>(m.emission_r.data(), surf.material),
                                            simd::gather<V>(m.emission_g.data(), surf.material),
                                            simd::gather<V>(m.emission_b.data(), surf.material));
                }
            }
            if (emitters) {
                color = select(on_emitter, glow, color);
                simd::store_index<V>(&s_.glow[i], simd::select(on_emitter, simd::index_of<V>(1), simd::index_of<V>(0)));
            }
            store3(s_.color_r, s_.color_g, s_.color_b, i, color);
            any_hit = any_hit || simd::any(hit_lanes(hit));
        }

        if (glass && any_hit && on(Effect::absorption)) absorb(st);

        const bool lighting = on(Effect::diffuse) || on(Effect::specular);
        if (any_hit && lighting) {
            for (std::size_t li = 0; li < lights_.lights.size(); ++li) {
                const Light& light = lights_.lights[li];
                const bool area = light.type == LightType::rect || light.type == LightType::disc;
                if constexpr (kWithArea) {
                    if (area && light.adaptive) {
                        adaptive_area_light(st, light, static_cast<std::uint32_t>(li), depth);
                        continue;
                    }
                    if (area) {
                        for (int k = 0; k < light.samples; ++k) {
                            area_offsets(st, light, static_cast<std::uint32_t>(li), k, depth);
                            add_light(st, light, counts_.area_shadow, light.centre_highlights, [&](std::size_t i, const Vec3<V>& p) {
                                return sample_area_light(light, p, simd::load<V>(&s_.offset_a[i]),
                                                         simd::load<V>(&s_.offset_b[i]));
                            });
                        }
                        continue;
                    }
                }
                if (area) continue;  // not reached: compile turns area lights into points without the effect
                add_light(st, light, counts_.shadow, false,
                          [&](std::size_t, const Vec3<V>& p) { return sample_light<V, kWithNonLocal>(light, p); });
            }
        }

        contribute(st, depth);
        if constexpr (kWithSecondary) {
            if (next != nullptr && any_hit) {
                spawn(st, *next);
                return true;
            }
        }
        return false;
    }

    // Beer-Lambert: a ray whose segment ends on the back face of a transparent solid ran inside
    // it for t; its weight (so its local term and its children) is multiplied by exp(-sigma t).
    void absorb(RayStream& st) {
        const std::size_t n = st.rays.count;
        const MaterialSoA& mats = sc_.materials;
        for (std::size_t i = 0; i < n; i += w) {
            const HitPacket<V> hit = load_hits<V>(st.hits, i);
            const simd::index_t<V> mat = simd::load_index<V>(&s_.material[i]);
            const simd::mask_t<V> front = simd::to_float_mask(simd::load_index<V>(&s_.front[i]) != simd::index_of<V>(0));
            const V kt = simd::gather<V>(mats.transparency.data(), mat);
            const simd::mask_t<V> leaving = hit_lanes(hit) && simd::mask_not(front) && (kt > V(0));
            if (simd::none(leaving)) continue;
            const Vec3<V> sigma = gather3<V>(mats.absorb_r, mats.absorb_g, mats.absorb_b, mat);
            const Vec3<V> weight = load3<V>(st.weight_r, st.weight_g, st.weight_b, i);
            store3(st.weight_r, st.weight_g, st.weight_b, i, select(leaving, mul(weight, beer_lambert(sigma, hit.t)), weight));
        }
    }

    // Offsets (a, b) of sample k of an area light for every ray of the stream: stratified over
    // the light's samples, jittered by the hash of (ray key, depth, light, k).
    void area_offsets(const RayStream& st, const Light& light, std::uint32_t li, int k, int depth) {
        const std::size_t padded = st.rays.padded();
        s_.offset_a.assign(padded, 0.0f);
        s_.offset_b.assign(padded, 0.0f);
        const std::uint32_t salt = mix32((li << 20) ^ (static_cast<std::uint32_t>(depth) << 16) ^ static_cast<std::uint32_t>(k));
        for (std::size_t i = 0; i < st.rays.count; ++i) {
            const std::uint32_t h = hash2(st.key[i], salt);
            double x, y;
            stratified(k, light.samples, unit_float(h), unit_float(mix32(h)), x, y);
            double a = 2.0 * x - 1.0, b = 2.0 * y - 1.0;
            if (light.type == LightType::disc) {  // Shirley & Chiu's concentric square-to-disc map
                double r = 0, phi = 0;
                if (a * a > b * b) {
                    r = a;
                    phi = (std::numbers::pi / 4) * (b / a);
                } else if (b != 0) {
                    r = b;
                    phi = std::numbers::pi / 2 - (std::numbers::pi / 4) * (a / b);
                }
                a = r * std::cos(phi);
                b = r * std::sin(phi);
            }
            s_.offset_a[i] = static_cast<float>(a);
            s_.offset_b[i] = static_cast<float>(b);
        }
    }

    // One light (or one sample point of an area light): shadow rays for the lanes it reaches,
    // then the Phong term where unoccluded. `sample(i, p)` gives the LightSample of packet i.
    // centre_highlight: the highlight's direction is the light's centre's, not the sample's.
    template <class Sampler>
    void add_light(const RayStream& st, const Light& light, std::uint64_t& shadow_count, bool centre_highlight,
                   const Sampler& sample) {
        add_light(st, light, shadow_count, centre_highlight, sample, LightTarget{&s_.color_r, &s_.color_g, &s_.color_b});
    }

    // Where add_light puts a light's Phong term (r, g, b) and, for adaptive area lights, which
    // rays trace shadow rays: those `traced` marks (null: all); the others count as unoccluded
    // where `clear` marks them, else as occluded. `lit` (if given) counts the samples that lit
    // each ray.
    struct LightTarget {
        AlignedVector<float>*r, *g, *b;
        AlignedVector<std::int32_t>* lit = nullptr;
        const AlignedVector<std::int32_t>* traced = nullptr;
        const AlignedVector<std::int32_t>* clear = nullptr;
    };

    template <class Sampler>
    void add_light(const RayStream& st, const Light& light, std::uint64_t& shadow_count, bool centre_highlight,
                   const Sampler& sample, const LightTarget& target) {
        const auto marked = [&](const AlignedVector<std::int32_t>* column, std::size_t i) {
            return column ? simd::to_float_mask(simd::load_index<V>(&(*column)[i]) != simd::index_of<V>(0))
                          : simd::mask_of<V>(true);
        };
        const RaySoA& rays = st.rays;
        const HitSoA& hits = st.hits;
        const std::size_t n = rays.count;
        const std::size_t np = simd::is_simd_v<V> ? rays.padded() : n;
        const std::size_t padded = rays.padded();
        const V rel(sc_.shadow_offset);
        const bool shadows = light.casts_shadows && on(Effect::shadows);
        if (shadows) {
            s_.shadow_rays.resize(n);
            std::uint64_t active = 0;
            for (std::size_t i = 0; i < np; i += w) {
                const RayPacket<V> ray = load_rays<V>(rays, i);
                const HitPacket<V> hit = load_hits<V>(hits, i);
                const Vec3<V> p = load3<V>(s_.pos_x, s_.pos_y, s_.pos_z, i);
                const Vec3<V> nrm = load3<V>(s_.nrm_x, s_.nrm_y, s_.nrm_z, i);
                const LightSample<V> ls = sample(i, p);
                const simd::mask_t<V> lit =
                    hit_lanes(hit) && (dot(nrm, ls.dir) > V(0)) && reaches(ls) && marked(target.traced, i);
                const Vec3<V> org = offset_origin(sc_.accuracy.offset, p, nrm, ray.org, hit.t, rel);
                const RayPacket<V> shadow{org, ls.dir, simd::select(lit, V(0), V(1)),
                                          simd::select(lit, ls.distance, V(0))};
                simd::store<V>(&s_.shadow_rays.org_x[i], shadow.org.x);
                simd::store<V>(&s_.shadow_rays.org_y[i], shadow.org.y);
                simd::store<V>(&s_.shadow_rays.org_z[i], shadow.org.z);
                simd::store<V>(&s_.shadow_rays.dir_x[i], shadow.dir.x);
                simd::store<V>(&s_.shadow_rays.dir_y[i], shadow.dir.y);
                simd::store<V>(&s_.shadow_rays.dir_z[i], shadow.dir.z);
                simd::store<V>(&s_.shadow_rays.t_min[i], shadow.t_min);
                simd::store<V>(&s_.shadow_rays.t_max[i], shadow.t_max);
                active += static_cast<std::uint64_t>(simd::count(lit));
            }
            shadow_count += active;
            s_.occluded.assign(padded, 0);
            if (active > 0) trace_occluded<V>(casters_, s_.shadow_rays, s_.occluded);
        }
        const bool through_glass = kWithSecondary && shadows && on(Effect::transmitted_shadows);
        if (through_glass)
            counts_.transmitted_shadow += light_through_glass<V>(casters_, s_.shadow_rays, s_.occluded, on(Effect::absorption),
                                                                 s_.glass, s_.light_r, s_.light_g, s_.light_b);
        for (std::size_t i = 0; i < np; i += w) {
            const RayPacket<V> ray = load_rays<V>(rays, i);
            const HitPacket<V> hit = load_hits<V>(hits, i);
            const simd::mask_t<V> hit_mask = hit_lanes(hit);
            if (simd::none(hit_mask)) continue;
            const Vec3<V> p = load3<V>(s_.pos_x, s_.pos_y, s_.pos_z, i);
            const Vec3<V> nrm = load3<V>(s_.nrm_x, s_.nrm_y, s_.nrm_z, i);
            const LightSample<V> ls = sample(i, p);
            simd::mask_t<V> lit = hit_mask && (dot(nrm, ls.dir) > V(0)) && reaches(ls);
            Vec3<V> radiance = ls.radiance;
            const simd::mask_t<V> traced = marked(target.traced, i);
            if (through_glass) {
                const Vec3<V> through = load3<V>(s_.light_r, s_.light_g, s_.light_b, i);
                const Vec3<V> one(V(1), V(1), V(1));
                radiance = mul(radiance, select(traced, through, one));
                lit = lit && reaches(LightSample<V>{ls.dir, ls.distance, radiance});
            } else if (shadows) {
                lit = lit && simd::mask_not(traced && simd::to_float_mask(simd::load_index<V>(&s_.occluded[i]) !=
                                                                          simd::index_of<V>(0)));
            }
            if (target.traced) lit = lit && (traced || marked(target.clear, i));
            if (simd::none(lit)) continue;
            const MaterialPacket<V> mat = gather_material<V>(sc_.materials, simd::load_index<V>(&s_.material[i]));
            const Vec3<V> to_eye = -ray.dir;
            Vec3<V> f;
            if (kWithSpecular && centre_highlight) {
                const Vec3<V> centre(V(light.position.x), V(light.position.y), V(light.position.z));
                const Vec3<V> to_centre = normalize(centre - p);
                f = mul(phong_light<false>(nrm, ls.dir, to_eye, mat) + phong_highlight(nrm, to_centre, to_eye, mat),
                        radiance);
            } else {
                f = mul(phong_light<kWithSpecular>(nrm, ls.dir, to_eye, mat), radiance);
            }
            const Vec3<V> c = load3<V>(*target.r, *target.g, *target.b, i);
            store3(*target.r, *target.g, *target.b, i, select(lit, c + f, c));
            if (target.lit) {
                const simd::index_t<V> count = simd::load_index<V>(&(*target.lit)[i]);
                simd::store_index<V>(&(*target.lit)[i],
                                     count + simd::select(lit, simd::index_of<V>(1), simd::index_of<V>(0)));
            }
        }
    }

    // An adaptive area light: shadow rays to the first samples first: the strata at the corners and
    // the centre of its grid of N (and the edges' midpoints from N = 25), spanning the light, as
    // POV-Ray's adaptive area_light starts from the corners. A ray those all reach (outside every shadow) takes the other samples unshadowed,
    // a ray none of them reach (the umbra) takes nothing more, and only a ray where they disagree
    // (the penumbra) traces shadow rays to the other samples too. Every sample's Phong term is
    // still computed, at the same stratified offsets as the full light, so wherever the first
    // samples are right about the rest, the image is the full light's.
    void adaptive_area_light(const RayStream& st, const Light& light, std::uint32_t li, int depth) {
        const std::size_t n = st.rays.count;
        const std::size_t padded = st.rays.padded();
        const int n_samples = light.samples;
        const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n_samples))));
        const int rows = (n_samples + cols - 1) / cols;
        const auto first_sample = [&](int k) {
            const int col = k % cols, row = k / cols;
            const bool edge_col = col == 0 || col == cols - 1 || (n_samples >= 25 && col == cols / 2);
            const bool edge_row = row == 0 || row == rows - 1 || (n_samples >= 25 && row == rows / 2);
            const bool last = k == n_samples - 1;  // the last row may be short: its last sample is a corner
            return (edge_col && edge_row) || (col == cols / 2 && row == rows / 2) || last;
        };
        s_.area_lit.assign(padded, 0);
        const auto sampler = [&](std::size_t i, const Vec3<V>& p) {
            return sample_area_light(light, p, simd::load<V>(&s_.offset_a[i]), simd::load<V>(&s_.offset_b[i]));
        };
        int first = 0;
        for (int k = 0; k < n_samples; ++k) {
            if (!first_sample(k)) continue;
            ++first;
            area_offsets(st, light, li, k, depth);
            add_light(st, light, counts_.area_shadow, light.centre_highlights, sampler,
                      LightTarget{&s_.color_r, &s_.color_g, &s_.color_b, &s_.area_lit, nullptr, nullptr});
        }
        s_.area_refine.assign(padded, 0);
        s_.area_clear.assign(padded, 0);
        for (std::size_t i = 0; i < n; ++i) {
            s_.area_refine[i] = s_.area_lit[i] > 0 && s_.area_lit[i] < first ? 1 : 0;
            s_.area_clear[i] = s_.area_lit[i] == first ? 1 : 0;
        }
        for (int k = 0; k < n_samples; ++k) {
            if (first_sample(k)) continue;
            area_offsets(st, light, li, k, depth);
            add_light(st, light, counts_.area_shadow, light.centre_highlights, sampler,
                      LightTarget{&s_.color_r, &s_.color_g, &s_.color_b, nullptr, &s_.area_refine, &s_.area_clear});
        }
    }

    // Each ray's radiance (local shading where it hit, background or emitter glow where not),
    // times its weight, into acc[slot]: stored for camera rays (distinct slots), added after.
    void contribute(RayStream& st, int depth) {
        const std::size_t n = st.rays.count;
        const Vec3<V> background(V(sc_.background.x), V(sc_.background.y), V(sc_.background.z));
        const bool transparency = kWithSecondary && on(Effect::refraction);
        const bool emitters = on(Effect::visible_lights);
        const bool weighted = depth > 0 || (transparency && on(Effect::absorption));
        for (std::size_t i = 0; i < n; i += w) {
            const HitPacket<V> hit = load_hits<V>(st.hits, i);
            const simd::mask_t<V> hit_mask = hit_lanes(hit);
            Vec3<V> local = load3<V>(s_.color_r, s_.color_g, s_.color_b, i);
            if (transparency) {
                const V kt = simd::gather<V>(sc_.materials.transparency.data(), simd::load_index<V>(&s_.material[i]));
                local = local * (V(1) - kt);
            }
            Vec3<V> miss = background;
            if (emitters) {  // an emitter lane is a miss whose colour slot holds the glow
                const simd::mask_t<V> glowing =
                    simd::to_float_mask(simd::load_index<V>(&s_.glow[i]) != simd::index_of<V>(0));
                miss = select(glowing, load3<V>(s_.color_r, s_.color_g, s_.color_b, i), background);
            }
            Vec3<V> c = select(hit_mask, local, miss);
            c = Vec3<V>(finite_or_zero(c.x), finite_or_zero(c.y), finite_or_zero(c.z));
            if (weighted) c = mul(c, load3<V>(st.weight_r, st.weight_g, st.weight_b, i));
            store3(s_.color_r, s_.color_g, s_.color_b, i, c);
        }
        for (std::size_t k = 0; k < n; ++k) {
            const auto slot = static_cast<std::size_t>(st.slot[k]);
            if (depth == 0) {
                s_.acc_r[slot] = s_.color_r[k];
                s_.acc_g[slot] = s_.color_g[k];
                s_.acc_b[slot] = s_.color_b[k];
            } else {
                s_.acc_r[slot] += s_.color_r[k];
                s_.acc_g[slot] += s_.color_g[k];
                s_.acc_b[slot] += s_.color_b[k];
            }
        }
    }

    // The next generation: a reflection ray for every hit lane with kr > 0, a refraction ray
    // (or, past the critical angle, a totally reflected one) for every lane with kt > 0, each
    // only if its weight reaches min_weight, compacted into `next` in ray order. Packets where
    // no lane needs one are skipped.
    void spawn(const RayStream& st, RayStream& next) {
        const std::size_t n = st.rays.count;
        const std::size_t np = simd::is_simd_v<V> ? st.rays.padded() : n;
        reset_stream(next, 2 * n);
        std::size_t m = 0;
        const V rel(sc_.shadow_offset);
        const MaterialSoA& mats = sc_.materials;
        const bool reflection = on(Effect::reflection);
        const bool refraction = on(Effect::refraction);
        const bool merged = sc_.accuracy.interfaces == InterfaceMethod::merged;
        // A child whose weight w (its largest component) is below min_weight is left out while
        // the weight its pixel sample has left out stays within min_weight: the light lost per
        // sample is at most min_weight times the brightest radiance a ray brings back.
        const float floor = sc_.min_weight;
        const auto keep = [&](std::size_t k, float r, float g, float b) {
            const float wt = std::max(r, std::max(g, b));
            float& lost = s_.pruned_weight[static_cast<std::size_t>(st.slot[k])];
            if (!(wt < floor) || lost + wt > floor) return true;
            lost += wt;
            ++counts_.pruned;
            return false;
        };
        alignas(64) float ox[w], oy[w], oz[w], dx[w], dy[w], dz[w], wr[w], wg[w], wb[w];
        alignas(64) float tx[w], ty[w], tz[w], ex[w], ey[w], ez[w], vr[w], vg[w], vb[w];
        for (std::size_t i = 0; i < np; i += w) {
            const RayPacket<V> ray = load_rays<V>(st.rays, i);
            const HitPacket<V> hit = load_hits<V>(st.hits, i);
            const simd::mask_t<V> hit_mask = hit_lanes(hit);
            if (simd::none(hit_mask)) continue;
            const simd::index_t<V> mat = simd::load_index<V>(&s_.material[i]);
            const V kr = reflection ? simd::gather<V>(mats.reflectivity.data(), mat) : V(0);
            const V kt = refraction ? simd::gather<V>(mats.transparency.data(), mat) : V(0);
            const simd::mask_t<V> mirror = hit_mask && (kr > V(0));
            const simd::mask_t<V> glass = hit_mask && (kt > V(0));
            if (simd::none(mirror || glass)) continue;
            const Vec3<V> p = load3<V>(s_.pos_x, s_.pos_y, s_.pos_z, i);
            const Vec3<V> nrm = load3<V>(s_.nrm_x, s_.nrm_y, s_.nrm_z, i);
            const Vec3<V> weight = load3<V>(st.weight_r, st.weight_g, st.weight_b, i);
            const Vec3<V> mirror_weight = weight * kr;
            const Vec3<V> glass_weight =
                refraction ? mul(weight, gather3<V>(mats.transmit_r, mats.transmit_g, mats.transmit_b, mat)) : weight * kt;
            const unsigned mirror_bits = simd::bits(mirror);
            if (mirror_bits != 0) {
                const Vec3<V> org = offset_origin(p, nrm, ray.org, hit.t, rel);
                const Vec3<V> dir = reflect(ray.dir, nrm);
                const Vec3<V> wt = mirror_weight;
                simd::store<V>(ox, org.x), simd::store<V>(oy, org.y), simd::store<V>(oz, org.z);
                simd::store<V>(dx, dir.x), simd::store<V>(dy, dir.y), simd::store<V>(dz, dir.z);
                simd::store<V>(wr, wt.x), simd::store<V>(wg, wt.y), simd::store<V>(wb, wt.z);
            }
            const unsigned glass_bits = simd::bits(glass);
            if (glass_bits != 0) {
                const V ior = simd::gather<V>(mats.ior.data(), mat);
                const simd::mask_t<V> entering =
                    simd::to_float_mask(simd::load_index<V>(&s_.front[i]) != simd::index_of<V>(0));
                const V from = merged ? simd::load<V>(&s_.ior_from[i]) : V(1);
                const V eta = simd::select(entering, from / ior, ior);
                const Refraction<V> r = refract(ray.dir, nrm, eta);
                // The refracted ray starts on the far side; a totally reflected one on this side.
                const Vec3<V> side = select(r.total, nrm, -nrm);
                const Vec3<V> org = offset_origin(p, side, ray.org, hit.t, rel);
                const Vec3<V> wt = glass_weight;
                simd::store<V>(tx, org.x), simd::store<V>(ty, org.y), simd::store<V>(tz, org.z);
                simd::store<V>(ex, r.dir.x), simd::store<V>(ey, r.dir.y), simd::store<V>(ez, r.dir.z);
                simd::store<V>(vr, wt.x), simd::store<V>(vg, wt.y), simd::store<V>(vb, wt.z);
            }
            const float inf = std::numeric_limits<float>::infinity();
            for (std::size_t lane = 0; lane < w && i + lane < n; ++lane) {
                const std::size_t k = i + lane;
                if (((mirror_bits >> lane) & 1u) && keep(k, wr[lane], wg[lane], wb[lane])) {
                    next.rays.set(m, {ox[lane], oy[lane], oz[lane]}, {dx[lane], dy[lane], dz[lane]}, 0.0f, inf);
                    next.slot[m] = st.slot[k];
                    next.key[m] = hash2(st.key[k], 1u);
                    next.weight_r[m] = wr[lane], next.weight_g[m] = wg[lane], next.weight_b[m] = wb[lane];
                    ++m;
                    ++counts_.reflection;
                }
                if (((glass_bits >> lane) & 1u) && keep(k, vr[lane], vg[lane], vb[lane])) {
                    next.rays.set(m, {tx[lane], ty[lane], tz[lane]}, {ex[lane], ey[lane], ez[lane]}, 0.0f, inf);
                    next.slot[m] = st.slot[k];
                    next.key[m] = hash2(st.key[k], 2u);
                    next.weight_r[m] = vr[lane], next.weight_g[m] = vg[lane], next.weight_b[m] = vb[lane];
                    ++m;
                    ++counts_.refraction;
                }
            }
        }
        shrink_stream(next, m);
    }

    const CompiledScene& sc_;
    const CompiledScene& casters_;  // what shadow rays meet: the scene, or its shadow-casting objects
    const LightTable& lights_;  // the scene's, or its copy with headlights aimed from the render's camera
    TileScratch& s_;
    RayCounts& counts_;
};

}  // namespace lanecast::integrator
