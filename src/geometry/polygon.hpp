// SPDX-License-Identifier: Apache-2.0
// src/geometry/polygon.hpp — ray/planar-polygon intersection over the lane type V, and polygon
// construction. Convex and general (concave, self-intersecting, with holes) polygons alike.
//
// A polygon is one or more closed loops of coplanar vertices, filled by the even-odd rule (a
// point is inside when a ray from it crosses the loops an odd number of times, so a loop inside
// another is a hole), as POV-Ray's polygon; the test is the crossing-number test of E. Haines,
// "Point in Polygon Strategies", Graphics Gems IV (1994):
//  1. t from the polygon's plane exactly as plane.hpp (NaN for rays parallel to the plane or with
//     a non-finite direction, so they never hit). Lanes outside [t_min, t_limit] are dead
//     (t_limit: the current hit's t, or t_max for shadow rays); a packet without a live lane
//     returns before the edges.
//  2. The hit point's 2-D coordinates in the polygon's own frame, a = (o - origin).u + t (d.u)
//     and b likewise with v (origin: the first loop's vertex centroid, so the coordinates stay
//     small), and the loops' 2-D bounding rectangle: lanes outside it are dead too, and a packet
//     without a live lane skips the edges.
//  3. Crossing test along +a: edge (x0, y0) -> (x1, y1) is crossed when it straddles b half-open,
//     (y0 > b) != (y1 > b), and a < x0 + (b - y0) slope. The half-open rule counts a vertex level
//     with the point once for the two edges that share it (the closed rule, min y <= b <= max y,
//     counts it twice: test_polygon.cpp's "level with a vertex" case fails with it) and never
//     counts a horizontal edge. The slope (x1 - x0) / (y1 - y0) is precomputed per edge, one fma
//     per edge and lane instead of a division. The loop runs over the polygon's edges, the same
//     count for every lane, and skips an edge that no lane's line meets (a packet-level branch
//     that changes no lane's bits); there is no per-lane branch.
// Normal: the plane's, uniform over the polygon; it points to the side from which the first loop
// winds counter-clockwise. The hit record's u and v carry (a, b), the point's polygon-frame
// coordinates.
//
// Every test reads every edge (as POV-Ray's polygon does): a polygon of thousands of edges would
// want a 2-D grid of its edges, which this kernel does not have.
//
// Construction (double, scene compile time): the object transform is applied to the vertices (an
// affine map keeps a plane a plane); the normal is Newell's (the first loop's area vector, right
// for concave loops too), the plane passes through the first loop's vertex centroid, and every
// vertex must lie within 1e-6 of the polygon's extent off that plane. Errors name the loop and
// the vertex (for a bent polygon, the one vertex whose removal leaves the rest coplanar, if
// there is one, else the vertex farthest off the plane).
#pragma once

#include "soa/bounds.hpp"
#include "soa/primitives.hpp"
#include "soa/rays.hpp"
#include "soa/transform.hpp"
#include "src/geometry/plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lanecast {

// ---- kernels ----------------------------------------------------------------------------------

// Steps 1-3 for polygon i of the table (broadcast: one polygon, the rays varying; the edge data
// are read as scalars, so the loop is uniform). The candidate's (u, v) are the point's polygon-
// frame coordinates (a, b); found implies (a, b) inside the polygon.
template <class V>
inline HitCandidate<V> polygon_candidate(const RayPacket<V>& ray, const PolygonSoA& s, std::size_t i,
                                         const V& t_limit) noexcept {
    const Vec3<V> n{column_broadcast<V>(s.normal_x, i), column_broadcast<V>(s.normal_y, i), column_broadcast<V>(s.normal_z, i)};
    const V t = plane_distance(ray, n, column_broadcast<V>(s.offset, i));
    HitCandidate<V> c{simd::is_finite(t) && (t >= ray.t_min) && (t <= t_limit), t, V(0), V(0)};
    if (simd::none(c.found)) return c;
    const Vec3<V> origin{column_broadcast<V>(s.origin_x, i), column_broadcast<V>(s.origin_y, i), column_broadcast<V>(s.origin_z, i)};
    const Vec3<V> u{column_broadcast<V>(s.u_x, i), column_broadcast<V>(s.u_y, i), column_broadcast<V>(s.u_z, i)};
    const Vec3<V> v{column_broadcast<V>(s.v_x, i), column_broadcast<V>(s.v_y, i), column_broadcast<V>(s.v_z, i)};
    const Vec3<V> rel = ray.org - origin;
    // Dead lanes may hold any t (NaN included): their a and b are never used as a hit.
    const V a = simd::fma(t, dot(ray.dir, u), dot(rel, u));
    const V b = simd::fma(t, dot(ray.dir, v), dot(rel, v));
    c.u = a, c.v = b;
    c.found = c.found && (a >= column_broadcast<V>(s.rect_lo_a, i)) && (a <= column_broadcast<V>(s.rect_hi_a, i)) &&
              (b >= column_broadcast<V>(s.rect_lo_b, i)) && (b <= column_broadcast<V>(s.rect_hi_b, i));
    if (simd::none(c.found)) return c;
    simd::mask_t<V> odd = simd::mask_of<V>(false);
    const auto first = static_cast<std::size_t>(s.edge_begin[i]);
    const std::size_t last = first + static_cast<std::size_t>(s.edge_count[i]);
    for (std::size_t e = first; e < last; ++e) {
        const V y0(s.edge_y0[e]), y1(s.edge_y1[e]);
        const simd::mask_t<V> straddles = (y0 > b) != (y1 > b);
        if (simd::none(straddles)) continue;  // packet-level: no lane's line meets this edge
        const V x = simd::fma(b - y0, V(s.edge_slope[e]), V(s.edge_x0[e]));
        odd = odd != (straddles && (a < x));
    }
    c.found = c.found && odd;
    return c;
}

template <class V>
inline void intersect_polygon(const PolygonSoA& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                              HitPacket<V>& hit) noexcept {
    accept_candidate(hit, polygon_candidate(ray, s, i, hit.t), i, kind);
}

template <class V>
inline simd::mask_t<V> occluded_polygon(const PolygonSoA& s, std::size_t i, const RayPacket<V>& ray) noexcept {
    return polygon_candidate(ray, s, i, ray.t_max).found;
}

struct PolygonKind {
    using Table = PolygonSoA;
    static constexpr const char* name = "polygon";
    static constexpr bool bounded = true;

    template <class V>
    static void intersect(const Table& s, std::size_t i, std::int32_t kind, const RayPacket<V>& ray,
                          HitPacket<V>& hit) noexcept {
        intersect_polygon(s, i, kind, ray, hit);
    }
    template <class V>
    static simd::mask_t<V> occluded(const Table& s, std::size_t i, const RayPacket<V>& ray) noexcept {
        return occluded_polygon(s, i, ray);
    }
    template <class V>
    static Vec3<V> normal(const Table& s, const simd::index_t<V>& prim, const Vec3<V>&, const V&, const V&) noexcept {
        return {simd::gather<V>(s.normal_x.data(), prim), simd::gather<V>(s.normal_y.data(), prim),
                simd::gather<V>(s.normal_z.data(), prim)};
    }
    static Bounds3f bounds(const Table& s, std::size_t i) noexcept { return stored_bounds(s, i); }
};

// ---- construction (double, scene compile time) -------------------------------------------------

// One edge in the polygon's frame, as the kernel reads it.
struct PolygonEdge {
    double x0, y0, y1, slope;
};

struct PolygonPrimitive {
    Vec3<double> normal{0, 0, 1}, origin{0, 0, 0}, u{1, 0, 0}, v{0, 1, 0};
    double offset = 0;
    double rect_lo_a = 0, rect_lo_b = 0, rect_hi_a = 0, rect_hi_b = 0;
    std::vector<PolygonEdge> edges;          // the loops' edges, loop after loop
    std::vector<std::size_t> loop_sizes;     // edges (= vertices) per loop
    Bounds3f bounds;
};

// A polygon that cannot be built: the message, and the loop and vertex it is about (vertex
// kNoVertex: the loop as a whole).
struct PolygonError : std::invalid_argument {
    static constexpr std::size_t kNoVertex = std::numeric_limits<std::size_t>::max();
    std::size_t loop, vertex;
    PolygonError(const std::string& what, std::size_t loop_, std::size_t vertex_ = kNoVertex)
        : std::invalid_argument(what), loop(loop_), vertex(vertex_) {}
};

// Relative tolerance of the coplanarity check (distance off the plane / the polygon's extent).
inline constexpr double kPolygonPlanarity = 1e-6;

// The polygon of `loops` (object space) placed by object_to_world. Throws PolygonError unless
// there is at least one loop, every loop has at least 3 vertices, all finite, the first loop
// encloses a non-zero area and every vertex lies on its plane (kPolygonPlanarity), and
// std::invalid_argument on a singular or non-finite transform.
inline PolygonPrimitive make_polygon(const std::vector<std::vector<Vec3<double>>>& loops, const Affine3& object_to_world) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (loops.empty()) throw PolygonError("a polygon needs at least one loop", 0);
    std::vector<std::vector<Vec3<double>>> w(loops.size());
    for (std::size_t l = 0; l < loops.size(); ++l) {
        if (loops[l].size() < 3)
            throw PolygonError("a polygon loop needs at least 3 vertices, got " + std::to_string(loops[l].size()), l);
        for (std::size_t k = 0; k < loops[l].size(); ++k) {
            const Vec3<double> p = object_to_world.point(loops[l][k]);
            if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
                throw PolygonError("polygon vertex is not finite (after the transform)", l, k);
            w[l].push_back(p);
        }
    }
    // The first loop's plane without its vertex `skip` (none: kNoVertex): Newell's area vector
    // (twice the vector area) about the vertex centroid, so big coordinates do not cancel.
    struct LoopPlane {
        Vec3<double> centroid, area;
    };
    const auto first_loop_plane = [&](std::size_t skip) {
        std::vector<Vec3<double>> outer;
        for (std::size_t k = 0; k < w[0].size(); ++k)
            if (k != skip) outer.push_back(w[0][k]);
        LoopPlane p{{0, 0, 0}, {0, 0, 0}};
        for (const Vec3<double>& q : outer) p.centroid = p.centroid + q;
        p.centroid = p.centroid * (1.0 / static_cast<double>(outer.size()));
        for (std::size_t k = 0; k < outer.size(); ++k)
            p.area = p.area + cross(outer[k] - p.centroid, outer[(k + 1) % outer.size()] - p.centroid);
        return p;
    };
    const LoopPlane plane = first_loop_plane(PolygonError::kNoVertex);
    const Vec3<double> c = plane.centroid;
    double extent = 0;
    for (const auto& loop : w)
        for (const Vec3<double>& p : loop) extent = std::max(extent, length(p - c));
    const double area_len = length(plane.area);
    if (!(area_len > 1e-12 * extent * extent))
        throw PolygonError("the polygon's first loop encloses no area (its vertices are collinear or coincide)", 0);
    PolygonPrimitive g;
    g.normal = plane.area * (1.0 / area_len);
    g.origin = c;
    g.offset = dot(g.normal, c);
    // Coplanarity. The vertex farthest off the plane is reported, unless the first loop has one
    // vertex without which every other vertex is coplanar (one mistyped vertex tilts the whole
    // first-loop plane, so the farthest vertex may be another one): then that vertex.
    const double tolerance = kPolygonPlanarity * extent;
    const auto worst_off = [&](const Vec3<double>& n, const Vec3<double>& at, std::size_t skip) {
        std::pair<double, std::pair<std::size_t, std::size_t>> worst{0.0, {0, 0}};
        for (std::size_t l = 0; l < w.size(); ++l)
            for (std::size_t k = 0; k < w[l].size(); ++k) {
                const double off = (l == 0 && k == skip) ? 0.0 : std::fabs(dot(n, w[l][k] - at));
                if (off > worst.first) worst = {off, {l, k}};
            }
        return worst;
    };
    auto worst = worst_off(g.normal, c, PolygonError::kNoVertex);
    if (worst.first > tolerance) {
        if (w[0].size() >= 4 && w[0].size() <= 256) {
            for (std::size_t k = 0; k < w[0].size(); ++k) {
                const LoopPlane p = first_loop_plane(k);
                const double len = length(p.area);
                if (!(len > 1e-12 * extent * extent)) continue;
                if (worst_off(p.area * (1.0 / len), p.centroid, k).first <= tolerance) {
                    worst = {std::fabs(dot(p.area * (1.0 / len), w[0][k] - p.centroid)), {0, k}};
                    break;
                }
            }
        }
        const auto g3 = [](double x) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.3g", x);
            return std::string(buf);
        };
        throw PolygonError("polygon vertex lies " + g3(worst.first) + " off the plane of the others (tolerance " +
                               g3(tolerance) + "): a polygon's vertices must be coplanar",
                           worst.second.first, worst.second.second);
    }
    // In-plane frame: u perpendicular to n and to the axis n is least aligned with, v = n x u.
    const Vec3<double> an{std::fabs(g.normal.x), std::fabs(g.normal.y), std::fabs(g.normal.z)};
    const Vec3<double> axis = (an.x <= an.y && an.x <= an.z) ? Vec3<double>{1, 0, 0}
                              : (an.y <= an.z)                ? Vec3<double>{0, 1, 0}
                                                              : Vec3<double>{0, 0, 1};
    g.u = normalize(cross(g.normal, axis));
    g.v = cross(g.normal, g.u);
    // Edges in float frame coordinates, as the kernel compares them; the slope from those values.
    const auto to_f = [](double x) { return static_cast<double>(static_cast<float>(x)); };
    g.rect_lo_a = g.rect_lo_b = std::numeric_limits<double>::infinity();
    g.rect_hi_a = g.rect_hi_b = -std::numeric_limits<double>::infinity();
    Vec3<double> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    Vec3<double> hi = lo * -1.0;
    for (const auto& loop : w) {
        g.loop_sizes.push_back(loop.size());
        for (std::size_t k = 0; k < loop.size(); ++k) {
            const Vec3<double> p = loop[k] - c, q = loop[(k + 1) % loop.size()] - c;
            const double x0 = to_f(dot(p, g.u)), y0 = to_f(dot(p, g.v));
            const double x1 = to_f(dot(q, g.u)), y1 = to_f(dot(q, g.v));
            g.edges.push_back({x0, y0, y1, y1 != y0 ? (x1 - x0) / (y1 - y0) : 0.0});
            g.rect_lo_a = std::min(g.rect_lo_a, x0), g.rect_hi_a = std::max(g.rect_hi_a, x0);
            g.rect_lo_b = std::min(g.rect_lo_b, y0), g.rect_hi_b = std::max(g.rect_hi_b, y0);
            lo = {std::min(lo.x, loop[k].x), std::min(lo.y, loop[k].y), std::min(lo.z, loop[k].z)};
            hi = {std::max(hi.x, loop[k].x), std::max(hi.y, loop[k].y), std::max(hi.z, loop[k].z)};
        }
    }
    // World bounds: the vertices' box, padded outward (a hit point is rounded off the plane by a
    // few ulp of the coordinates).
    const double pad = 1e-6 * extent;
    const auto down = [](double x) { return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double x) { return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity()); };
    g.bounds.extend(Vec3<float>{down(lo.x - pad), down(lo.y - pad), down(lo.z - pad)});
    g.bounds.extend(Vec3<float>{up(hi.x + pad), up(hi.y + pad), up(hi.z + pad)});
    return g;
}

// Polygon i of the table, its edges appended at edge_begin (the caller sized the edge columns).
inline void store_polygon(PolygonSoA& s, std::size_t i, std::size_t edge_begin, const PolygonPrimitive& g,
                          std::int32_t material) noexcept {
    s.normal_x[i] = float(g.normal.x), s.normal_y[i] = float(g.normal.y), s.normal_z[i] = float(g.normal.z);
    s.offset[i] = float(g.offset);
    s.origin_x[i] = float(g.origin.x), s.origin_y[i] = float(g.origin.y), s.origin_z[i] = float(g.origin.z);
    s.u_x[i] = float(g.u.x), s.u_y[i] = float(g.u.y), s.u_z[i] = float(g.u.z);
    s.v_x[i] = float(g.v.x), s.v_y[i] = float(g.v.y), s.v_z[i] = float(g.v.z);
    s.rect_lo_a[i] = float(g.rect_lo_a), s.rect_lo_b[i] = float(g.rect_lo_b);
    s.rect_hi_a[i] = float(g.rect_hi_a), s.rect_hi_b[i] = float(g.rect_hi_b);
    s.bound_lo_x[i] = g.bounds.lo.x, s.bound_lo_y[i] = g.bounds.lo.y, s.bound_lo_z[i] = g.bounds.lo.z;
    s.bound_hi_x[i] = g.bounds.hi.x, s.bound_hi_y[i] = g.bounds.hi.y, s.bound_hi_z[i] = g.bounds.hi.z;
    s.edge_begin[i] = static_cast<std::int32_t>(edge_begin);
    s.edge_count[i] = static_cast<std::int32_t>(g.edges.size());
    s.material[i] = material;
    for (std::size_t k = 0; k < g.edges.size(); ++k) {
        const PolygonEdge& e = g.edges[k];
        s.edge_x0[edge_begin + k] = float(e.x0), s.edge_y0[edge_begin + k] = float(e.y0);
        s.edge_y1[edge_begin + k] = float(e.y1), s.edge_slope[edge_begin + k] = float(e.slope);
    }
}

// A table of the given polygons (tests, benchmarks, the scene compiler).
inline PolygonSoA polygon_table(const std::vector<PolygonPrimitive>& polygons, const std::vector<std::int32_t>& materials) {
    PolygonSoA s;
    s.resize(polygons.size());
    std::size_t edges = 0;
    for (const PolygonPrimitive& g : polygons) edges += g.edges.size();
    s.resize_edges(edges);
    std::size_t next = 0;
    for (std::size_t i = 0; i < polygons.size(); ++i) {
        store_polygon(s, i, next, polygons[i], i < materials.size() ? materials[i] : 0);
        next += polygons[i].edges.size();
    }
    return s;
}

}  // namespace lanecast
