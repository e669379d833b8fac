// SPDX-License-Identifier: Apache-2.0
// src/geometry/tessellate.cpp — height fields, bicubic patches and smooth vertex normals as
// triangle meshes (see tessellate.hpp for the bounds used).
#include "src/geometry/tessellate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

namespace lanecast {

namespace {

Vec3<double> face_cross(const std::vector<Vec3<double>>& v, const Face& f) noexcept {
    return cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]);
}

double length(const Vec3<double>& a) noexcept { return std::sqrt(dot(a, a)); }

// Bernstein basis of degree 3 at t, and its derivative.
std::array<double, 4> bernstein3(double t) noexcept {
    const double s = 1 - t;
    return {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
}
std::array<double, 4> bernstein3_derivative(double t) noexcept {
    const double s = 1 - t;
    return {-3 * s * s, 3 * s * s - 6 * t * s, 6 * t * s - 3 * t * t, 3 * t * t};
}

const Vec3<double>& at(const PatchPoints& p, int i, int j) noexcept { return p[static_cast<std::size_t>(4 * j + i)]; }

}  // namespace

std::vector<Vec3<double>> smooth_vertex_normals(const std::vector<Vec3<double>>& vertices,
                                                const std::vector<Face>& faces) {
    // Weld by exact position: one slot per distinct position.
    std::map<std::tuple<double, double, double>, std::size_t> slot_of;
    std::vector<std::size_t> slot(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const auto key = std::make_tuple(vertices[i].x, vertices[i].y, vertices[i].z);
        slot[i] = slot_of.emplace(key, slot_of.size()).first->second;
    }
    std::vector<Vec3<double>> sum(slot_of.size(), Vec3<double>{0, 0, 0});
    for (const Face& f : faces) {
        const Vec3<double> n = face_cross(vertices, f);
        for (std::int32_t k : f) sum[slot[static_cast<std::size_t>(k)]] = sum[slot[static_cast<std::size_t>(k)]] + n;
    }
    std::vector<Vec3<double>> out(vertices.size(), Vec3<double>{0, 0, 0});
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const Vec3<double>& s = sum[slot[i]];
        const double len = length(s);
        if (len > 0 && std::isfinite(len)) out[i] = s * (1 / len);
    }
    return out;
}

TessellatedMesh height_field_mesh(const std::vector<double>& heights, int width, int depth, double water_level,
                                  bool smooth) {
    if (width < 2 || depth < 2) throw std::invalid_argument("a height field needs at least 2 x 2 heights");
    if (heights.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(depth))
        throw std::invalid_argument("height field size does not match its width and depth");
    TessellatedMesh m;
    m.vertices.reserve(heights.size());
    for (int j = 0; j < depth; ++j)
        for (int i = 0; i < width; ++i) {
            const double h = heights[static_cast<std::size_t>(j) * width + i];
            if (!std::isfinite(h))
                throw std::invalid_argument("height at (" + std::to_string(i) + ", " + std::to_string(j) +
                                            ") is not finite");
            m.vertices.push_back({double(i) / (width - 1), h, double(j) / (depth - 1)});
        }
    const auto id = [&](int i, int j) { return static_cast<std::int32_t>(j * width + i); };
    m.faces.reserve(2 * static_cast<std::size_t>(width - 1) * (depth - 1));
    for (int j = 0; j + 1 < depth; ++j)
        for (int i = 0; i + 1 < width; ++i) {
            const std::int32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
            const double top = std::max({m.vertices[a].y, m.vertices[b].y, m.vertices[c].y, m.vertices[d].y});
            if (top < water_level) continue;
            m.faces.push_back({a, d, c});
            m.faces.push_back({a, c, b});
        }
    if (smooth) m.normals = smooth_vertex_normals(m.vertices, m.faces);
    return m;
}

Vec3<double> bezier_patch_point(const PatchPoints& p, double u, double v) noexcept {
    const auto bu = bernstein3(u), bv = bernstein3(v);
    Vec3<double> s{0, 0, 0};
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) s = s + at(p, i, j) * (bu[i] * bv[j]);
    return s;
}

void bezier_patch_partials(const PatchPoints& p, double u, double v, Vec3<double>& su, Vec3<double>& sv) noexcept {
    const auto bu = bernstein3(u), bv = bernstein3(v);
    const auto du = bernstein3_derivative(u), dv = bernstein3_derivative(v);
    su = sv = Vec3<double>{0, 0, 0};
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            su = su + at(p, i, j) * (du[i] * bv[j]);
            sv = sv + at(p, i, j) * (bu[i] * dv[j]);
        }
}

namespace {
struct SecondPartialBounds {
    double uu = 0, uv = 0, vv = 0;
};
SecondPartialBounds second_partial_bounds(const PatchPoints& p) noexcept {
    SecondPartialBounds m;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 2; ++i) {
            m.uu = std::max(m.uu, length(at(p, i + 2, j) - at(p, i + 1, j) * 2.0 + at(p, i, j)));
            m.vv = std::max(m.vv, length(at(p, j, i + 2) - at(p, j, i + 1) * 2.0 + at(p, j, i)));
        }
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
            m.uv = std::max(m.uv, length(at(p, i + 1, j + 1) - at(p, i + 1, j) - at(p, i, j + 1) + at(p, i, j)));
    m.uu *= 6, m.vv *= 6, m.uv *= 9;
    return m;
}
}  // namespace

double bezier_patch_error_bound(const PatchPoints& p, int nu, int nv) noexcept {
    const SecondPartialBounds m = second_partial_bounds(p);
    const double hu = 1.0 / nu, hv = 1.0 / nv;
    return (hu * hu * m.uu + 2 * hu * hv * m.uv + hv * hv * m.vv) / 8;
}

std::array<int, 2> bezier_patch_grid(const PatchPoints& p, double tolerance, int max_cells) {
    if (!(tolerance > 0) || !std::isfinite(tolerance)) throw std::invalid_argument("tolerance must be > 0");
    const SecondPartialBounds m = second_partial_bounds(p);
    // h^2 M / 8 <= tolerance / 3 for each pure term, then the mixed term 2 hu hv M_uv / 8 <= tolerance / 3.
    double nu = std::max(1.0, std::ceil(std::sqrt(3 * m.uu / (8 * tolerance))));
    double nv = std::max(1.0, std::ceil(std::sqrt(3 * m.vv / (8 * tolerance))));
    const double mixed = 3 * m.uv / (4 * tolerance);  // needed nu * nv
    if (nu * nv < mixed) {
        const double scale = std::sqrt(mixed / (nu * nv));
        nu = std::ceil(nu * scale);
        nv = std::ceil(nv * scale);
    }
    if (!(nu <= max_cells && nv <= max_cells))
        throw std::invalid_argument("tolerance " + std::to_string(tolerance) + " needs a grid of " +
                                    std::to_string(static_cast<long long>(std::min(nu, 1e15))) + " x " +
                                    std::to_string(static_cast<long long>(std::min(nv, 1e15))) +
                                    " cells, more than " + std::to_string(max_cells) + " along u or v");
    return {static_cast<int>(nu), static_cast<int>(nv)};
}

TessellatedMesh bezier_patch_mesh(const PatchPoints& p, int nu, int nv, bool smooth) {
    if (nu < 1 || nv < 1) throw std::invalid_argument("a patch grid needs at least 1 x 1 cells");
    TessellatedMesh m;
    const int row = nu + 1;
    for (int b = 0; b <= nv; ++b)
        for (int a = 0; a <= nu; ++a) m.vertices.push_back(bezier_patch_point(p, double(a) / nu, double(b) / nv));
    const auto id = [&](int a, int b) { return static_cast<std::int32_t>(b * row + a); };
    for (int b = 0; b < nv; ++b)
        for (int a = 0; a < nu; ++a) {
            for (const Face& f : {Face{id(a, b), id(a + 1, b), id(a + 1, b + 1)}, Face{id(a, b), id(a + 1, b + 1), id(a, b + 1)}}) {
                const Vec3<double> n = face_cross(m.vertices, f);
                if (dot(n, n) > 0) m.faces.push_back(f);  // collapsed edges give zero-area triangles
            }
        }
    if (smooth) {
        const std::vector<Vec3<double>> mesh_normals = smooth_vertex_normals(m.vertices, m.faces);
        m.normals.resize(m.vertices.size());
        // The patch's scale: analytic normals shorter than ~1e-9 of it are a collapsed edge.
        double scale = 0;
        for (const Vec3<double>& q : p) scale = std::max(scale, length(q - p[0]));
        for (int b = 0; b <= nv; ++b)
            for (int a = 0; a <= nu; ++a) {
                Vec3<double> su, sv;
                bezier_patch_partials(p, double(a) / nu, double(b) / nv, su, sv);
                const Vec3<double> n = cross(su, sv);
                const double len = length(n);
                const std::size_t k = static_cast<std::size_t>(id(a, b));
                m.normals[k] = len > 1e-9 * scale * scale && std::isfinite(len) ? n * (1 / len) : mesh_normals[k];
            }
    }
    return m;
}

}  // namespace lanecast
