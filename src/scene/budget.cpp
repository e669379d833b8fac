// SPDX-License-Identifier: Apache-2.0
// src/scene/budget.cpp — memory and work estimates for a scene (see budget.hpp).
//
// Memory estimates are sums of the copies the pipeline keeps alive together, per element:
//   tessellated surface: the height or point input (8 bytes per vertex), TessellatedMesh's
//     vertices (24) and faces (12 per face), with smooth normals the weld map of
//     smooth_vertex_normals (a std::map node of ~80 bytes, the slot index 8, the sums 24) and
//     the normals (24); Description keeps the mesh.
//   imported mesh: assimp's scene (aiMesh positions and normals 12 + 12 per vertex, an aiFace
//     and its heap index array ~48 per face, and the importer's own buffers, measured at ~64 per
//     vertex for PLY), TriangleMesh (float: 12 + 12 per vertex, 12 per face), MeshDesc (double:
//     24 + 24 per vertex, 12 per face), plus the weld map when "smooth" has to compute normals.
//   compiled scene: the triangle table and the BVH per triangle (soa/primitives.hpp,
//     src/accel/bvh.hpp), a flat allowance per other primitive, the framebuffer per pixel
//     (soa/framebuffer.hpp).
// Measured against peak RSS less the ~140 MB the program and its libraries take at start
// (`/usr/bin/time -v lanecast render`, 2 threads): height fields of 1024 x 1024 and 2048 x 2048,
// flat and smooth, a 1024 x 1024 patch, W2's 64k spheres and the 1.3M-triangle PLY of W3: the
// estimates lie between 1.1x and 1.9x the measured peaks (over, never under: the budget errs on
// the safe side, and the phases' peaks, summed here, do not all coincide).
#include "src/scene/budget.hpp"

#include "soa/primitives.hpp"
#include "src/accel/bvh.hpp"
#include "soa/framebuffer.hpp"
#include "src/scene/description.hpp"
#include "src/shading/effects.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <variant>

namespace lanecast::scene {

namespace {

thread_local MemoryLedger* active_ledger = nullptr;

// Per vertex of a tessellated surface: its input value (8), TessellatedMesh/MeshDesc vertex (24).
constexpr double kTessellatedVertexBytes = 8 + 24;
// Per vertex with smooth normals: the weld map node (~80), slot (8), sum (24), normal (24).
constexpr double kSmoothNormalVertexBytes = 80 + 8 + 24 + 24;
// Per face of any mesh in the Description: three int32 indices.
constexpr double kMeshFaceBytes = 12;
// assimp's copy per vertex (positions, normals, the importer's buffers) and per face.
constexpr double kAssimpVertexBytes = 12 + 12 + 64;
constexpr double kAssimpFaceBytes = 48;
// TriangleMesh (float) plus MeshDesc (double) per vertex, positions and normals.
constexpr double kImportedVertexBytes = (12 + 12) + (24 + 24);
constexpr double kImportedFaceBytes = 12 + 12;
// Any primitive that is not a triangle (spheres, quadrics, CSG nodes, ...): its table row, its
// BVH share and its leaf-table copy, generously.
constexpr double kOtherPrimitiveBytes = 512;


}  // namespace

std::uint64_t default_max_memory() {
    if (const char* env = std::getenv("LANECAST_MAX_MEMORY"))
        if (const auto v = parse_size(env)) return *v;
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page_size = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || page_size <= 0) return 4ull << 30;  // unknown: a modest 4 GiB
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size) / 2;
}

Limits default_limits() { return {default_max_memory(), kDefaultMaxRays, 0, 0}; }

std::optional<std::uint64_t> parse_size(std::string_view text) {
    std::size_t i = 0;
    double value = 0;
    bool digits = false;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
        value = value * 10 + (text[i++] - '0');
        digits = true;
    }
    if (i < text.size() && text[i] == '.') {
        double scale = 0.1;
        for (++i; i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])); ++i, scale /= 10) {
            value += (text[i] - '0') * scale;
            digits = true;
        }
    }
    if (!digits) return std::nullopt;
    std::string_view unit = text.substr(i);
    double multiple = 1;
    if (!unit.empty()) {
        static constexpr std::string_view kUnits = "KMGT";
        const auto u = kUnits.find(static_cast<char>(std::toupper(static_cast<unsigned char>(unit[0]))));
        if (u != std::string_view::npos) {
            multiple = std::ldexp(1.0, 10 * static_cast<int>(u + 1));
            unit.remove_prefix(1);
            if (unit == "iB" || unit == "ib" || unit == "B" || unit == "b") unit = {};
        } else if (unit == "B" || unit == "b") {
            unit = {};
        }
    }
    if (!unit.empty()) return std::nullopt;
    const double bytes = std::floor(value * multiple);
    if (!(bytes >= 1) || bytes >= 0x1p63) return std::nullopt;
    return static_cast<std::uint64_t>(bytes);
}

std::string format_bytes(double bytes) {
    static const char* kUnits[] = {"KiB", "MiB", "GiB", "TiB", "PiB", "EiB"};
    if (bytes < 1024) return std::to_string(static_cast<long long>(bytes)) + " bytes";
    int u = -1;
    while (bytes >= 1024 && u + 1 < 6) bytes /= 1024, ++u;
    char buf[32];
    std::snprintf(buf, sizeof buf, bytes < 10 ? "%.2f %s" : bytes < 100 ? "%.1f %s" : "%.0f %s", bytes, kUnits[u]);
    return buf;
}

std::string MemoryLedger::charge(double bytes, const std::string& what) {
    const double total = static_cast<double>(used_) + bytes;
    if (total > static_cast<double>(limit_)) {
        std::string message = what + " needs about " + format_bytes(bytes);
        // The running total, where it matters (over 1% of the budget).
        if (static_cast<double>(used_) * 100 > static_cast<double>(limit_))
            message += ", on top of " + format_bytes(static_cast<double>(used_)) + " for the scene before it,";
        return message + (message.back() == ',' ? " " : ", ") + "over the memory budget of " + format_bytes(static_cast<double>(limit_)) + " (--max-memory)";
    }
    used_ = static_cast<std::uint64_t>(total);
    return {};
}

LedgerScope::LedgerScope(MemoryLedger& ledger) noexcept : previous_(active_ledger) { active_ledger = &ledger; }
LedgerScope::~LedgerScope() { active_ledger = previous_; }

std::string charge_memory(double bytes, const std::string& what, double compiled_part) {
    if (active_ledger != nullptr) {
        std::string why = active_ledger->charge(bytes, what);
        if (why.empty()) active_ledger->compiled_share += compiled_part;
        return why;
    }
    MemoryLedger alone(default_max_memory());
    return alone.charge(bytes, what);
}

double tessellated_mesh_bytes(double vertices, double faces, bool smooth) {
    return vertices * (kTessellatedVertexBytes + (smooth ? kSmoothNormalVertexBytes : 0)) + faces * kMeshFaceBytes;
}

double height_image_bytes(double pixels, int channels) {
    // OpenImageIO's float pixels, then the float heights (HeightImage; one channel: the same buffer).
    return pixels * (4.0 * std::max(channels, 1) + (channels == 1 ? 0.0 : 4.0));
}

double imported_mesh_bytes(double vertices, double faces, bool smooth) {
    return vertices * (kAssimpVertexBytes + kImportedVertexBytes + (smooth ? kSmoothNormalVertexBytes : 0)) +
           faces * (kAssimpFaceBytes + kImportedFaceBytes);
}

double mesh_compiled_bytes(double faces, bool normals) {
    const double row = TriangleSoA::kBytesPerTriangle + (normals ? TriangleSoA::kShadingNormalBytesPerTriangle : 0);
    return faces * (2 * row + kBvhBuildBytesPerPrimitive);
}

// Each object's share through its binding (src/shapes/binding.hpp: estimate, by default one
// primitive that is not a triangle).
double compiled_scene_bytes(const Description& d, int width, int height) {
    PrimitiveEstimate e;
    for (const ObjectDesc& o : d.objects)
        std::visit(
            [&](const auto& shape) {
                using Binding = binding_of<std::decay_t<decltype(shape)>>;
                if constexpr (has_estimate<Binding>) Binding::estimate(shape, e);
                else e.others += 1;
            },
            o.shape);
    return mesh_compiled_bytes(e.triangles, e.shading_normals) + e.others * (kOtherPrimitiveBytes + kBvhBuildBytesPerPrimitive) +
           static_cast<double>(width) * static_cast<double>(height) * Framebuffer::kBytesPerPixel;
}

RayEstimate estimated_rays(const Description& d, int width, int height) {
    std::uint32_t off = ~kBuildEffectBits;
    for (const std::string& name : d.render.disable_effects)
        if (const auto e = effect_from_name(name)) off |= static_cast<std::uint32_t>(*e);
    const auto enabled = [&](Effect e) { return (off & static_cast<std::uint32_t>(e)) == 0; };

    std::vector<bool> used(d.materials.size(), false);
    for (const ObjectDesc& o : d.objects) mark_used_materials(o, used);
    bool lit_material = false, mirror = false, glass = false, both = false;
    double most_kr = 0, most_kt = 0;  // the largest weight factor of a reflection and of a refraction
    for (std::size_t i = 0; i < d.materials.size(); ++i) {
        if (!used[i]) continue;
        const MaterialDesc& m = d.materials[i];
        lit_material = lit_material || (m.kd > 0 && enabled(Effect::diffuse)) || (m.ks > 0 && enabled(Effect::specular));
        const bool kr = m.reflectivity > 0 && enabled(Effect::reflection);
        const bool kt = m.kt() > 0 && enabled(Effect::refraction);
        mirror = mirror || kr;
        glass = glass || kt;
        if (kr) most_kr = std::max(most_kr, m.reflectivity);
        if (kt) most_kt = std::max(most_kt, m.transparency + m.filter * std::max({1.0, m.color.x, m.color.y, m.color.z}));
        both = both || (kr && kt);
    }
    const bool any_object = !d.objects.empty();

    RayEstimate r;
    const double pixels = static_cast<double>(width) * static_cast<double>(height);
    const int spp = enabled(Effect::supersampling) ? d.render.samples_per_pixel : 1;
    r.camera_rays = pixels * spp;
    // Adaptive anti-aliasing first traces a centre ray per pixel of every tile and of its
    // one-pixel border (render_tile.hpp): (W + 2 columns of tiles) x (H + 2 rows of tiles).
    if (spp > 1 && d.render.adaptive_threshold >= 0 && enabled(Effect::adaptive_aa)) {
        const double columns = std::ceil(double(width) / kTileSize), rows = std::ceil(double(height) / kTileSize);
        r.camera_rays += (width + 2 * columns) * (height + 2 * rows);
    }
    if (lit_material && any_object) {
        for (const LightDesc& l : d.lights) {
            const bool area = (l.type == LightType::rect || l.type == LightType::disc) &&
                              l.sampling == AreaSampling::area && enabled(Effect::area_lights);
            // An area light is evaluated at each sample even without shadows: count those too.
            if (area)
                r.shadow_per_hit += l.samples;
            else if (l.shadows && enabled(Effect::shadows))
                r.shadow_per_hit += 1;
        }
    }
    if ((mirror || glass) && any_object && d.render.max_depth > 0) {
        // Rays per camera ray at depth k: the paths of k bounces, r reflections and k - r
        // refractions, C(k, r) of each, whose weight bound most_kr^r most_kt^(k - r) reaches
        // min_weight (with min_weight 0, every path of the kinds the scene has).
        const double floor = d.render.min_weight;
        const auto traced = [&](int reflections, int refractions) {
            if ((reflections > 0 && !mirror) || (refractions > 0 && !glass)) return false;
            if (floor <= 0) return true;
            return reflections * std::log(std::max(most_kr, 1e-300)) + refractions * std::log(std::max(most_kt, 1e-300)) >=
                   std::log(floor);
        };
        r.generations = 1;
        for (int k = 1; k <= d.render.max_depth; ++k) {
            double paths = 0, choose = 1;  // C(k, reflections)
            for (int reflections = 0; reflections <= k; ++reflections) {
                if (reflections > 0) choose = choose * (k - reflections + 1) / reflections;
                if (traced(reflections, k - reflections)) paths += choose;
            }
            r.generations += paths;
        }
    }
    r.rays = r.camera_rays * (1 + r.shadow_per_hit) * r.generations;
    return r;
}

}  // namespace lanecast::scene
