// SPDX-License-Identifier: Apache-2.0
// bench/bench_shapes_cases.hpp — the bench_shapes cases, written once over a kernel namespace K
// that the including translation unit defines (`namespace K = lanecast;`), so another set of
// kernels (an older copy under test, say) can be registered beside them in one binary and
// measured in the same run. No include guard on purpose: each including TU defines its own K.
#include "bench/bench_shapes_common.hpp"

#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using lanecast::Affine3;
using lanecast::HitPacket;
using lanecast::RayPacket;
using lanecast::RaySoA;
using lanecast::Vec3;
using lanecast::bench_shapes::kCopies;
using lanecast::bench_shapes::RaySet;
using lanecast::bench_shapes::run_rays;
using lanecast::bench_shapes::shape_rays;
namespace simd = lanecast::simd;

// Each case's object and image-set framing, defined once: the benchmarks below and the POV-Ray
// scene writer (bench_quadric.cpp --write-pov) both build from these.
template <class Primitive>
struct ShapeCase {
    Primitive prim;
    Vec3<float> eye, lo, hi;  // shape_rays' eye and the box the rays are aimed into
};

// Ellipsoid (a closed quadric, as POV-Ray's quadric_ellipsoid micro-benchmark).
inline ShapeCase<K::QuadricPrimitive> ellipsoid_case(const Vec3<double>& shift = {}) {
    return {K::make_quadric(K::QuadricShape::ellipsoid, {1.0, 0.8, 0.9}, {}, Affine3::translate(shift)),
            {0, 0, -5}, {-1.001f, -0.801f, -0.901f}, {1.001f, 0.801f, 0.901f}};
}
// A clipped quadric: a cylinder cut to a box (the clip test on both roots).
inline ShapeCase<K::QuadricPrimitive> clipped_case(const Vec3<double>& shift = {}) {
    const K::QuadricPrimitive q0 = K::make_quadric(K::QuadricShape::cylinder, {1.0, 1.0, 1.0}, {},
                                                   Affine3::rotate({1, 0, 0}, 20), {true, {-1, -1, -1}, {1, 1, 1}});
    const K::QuadricPrimitive q =
        K::make_quadric(K::QuadricShape::cylinder, {1.0, 1.0, 1.0}, {},
                        then(Affine3::rotate({1, 0, 0}, 20), Affine3::translate(shift)), {true, {-1, -1, -1}, {1, 1, 1}});
    return {q, {0, 0, -5}, q0.bounds.lo, q0.bounds.hi};
}
// An unclipped general quadric (a rotated hyperboloid of one sheet: all ten coefficients live).
// Unbounded: tested against every ray, so the window is a fixed 3 x 3 square around it.
inline ShapeCase<K::QuadricPrimitive> general_case(const Vec3<double>& shift = {}) {
    const Affine3 m = then(then(Affine3::rotate({1, 1, 0}, 30), Affine3::translate({0.1, 0.2, 0.3})),
                           Affine3::translate(shift));
    return {K::make_quadric(K::QuadricShape::hyperboloid, {0.5, 0.7, 0.6}, {}, m), {0, 0, -5}, {-1.5f, -1.5f, 0},
            {1.5f, 1.5f, 0}};
}
// Torus R = 1, r = 0.25 seen from above at an angle, rays aimed into its bounding box.
inline ShapeCase<K::TorusPrimitive> torus_case(const Vec3<double>& shift = {}) {
    const K::TorusPrimitive t0 = K::make_torus(1.0, 0.25, Affine3::identity());
    const K::TorusPrimitive t = K::make_torus(1.0, 0.25, Affine3::translate(shift));
    return {t, {0, 3, -4}, t0.bounds.lo, t0.bounds.hi};
}

// A concave 5-pointed star (10 edges, outer radius 1, inner 0.42) tilted 35 degrees, seen from
// the front; rays aimed into its bounding box.
inline ShapeCase<K::PolygonPrimitive> polygon_case(const Vec3<double>& shift = {}) {
    std::vector<Vec3<double>> loop;
    for (int k = 0; k < 10; ++k) {
        const double a = 1.5707963267948966 + k * 3.141592653589793 / 5, r = (k % 2 == 0) ? 1.0 : 0.42;
        loop.push_back({r * std::cos(a), r * std::sin(a), 0});
    }
    const Affine3 tilt = Affine3::rotate({1, 0.5, 0}, 35);
    const K::PolygonPrimitive p0 = K::make_polygon({loop}, tilt);
    const K::PolygonPrimitive p = K::make_polygon({loop}, then(tilt, Affine3::translate(shift)));
    return {p, {0, 0, -5}, p0.bounds.lo, p0.bounds.hi};
}

// The same star as a prism of height 0.5 (y from -0.25 to 0.25), tilted so walls and a cap
// face the camera.
inline ShapeCase<K::PrismPrimitive> prism_case(const Vec3<double>& shift = {}) {
    std::vector<std::pair<double, double>> loop;
    for (int k = 0; k < 10; ++k) {
        const double a = 1.5707963267948966 + k * 3.141592653589793 / 5, r = (k % 2 == 0) ? 1.0 : 0.42;
        loop.push_back({r * std::cos(a), r * std::sin(a)});
    }
    const Affine3 tilt = then(Affine3::rotate({1, 0, 0}, -60), Affine3::rotate({0, 1, 0}, 20));
    const K::PrismPrimitive p0 = K::make_prism({loop}, -0.25, 0.25, tilt);
    const K::PrismPrimitive p = K::make_prism({loop}, -0.25, 0.25, then(tilt, Affine3::translate(shift)));
    return {p, {0, 0, -5}, p0.bounds.lo, p0.bounds.hi};
}

// The same star as a smooth Catmull-Rom loop (POV-Ray's cubic_spline point list), swept linearly
// or, conic, from y = 0.5 to 1 toward the apex; tilted as the prism.
inline ShapeCase<K::SplinePrismSoA::Row> curved_prism_case(bool conic, const Vec3<double>& shift) {
    std::vector<std::pair<double, double>> points;
    for (int k = 0; k < 10; ++k) {
        const double a = 1.5707963267948966 + k * 3.141592653589793 / 5, r = (k % 2 == 0) ? 1.0 : 0.42;
        points.push_back({r * std::cos(a), r * std::sin(a)});
    }
    std::vector<std::pair<double, double>> loop{points.back()};
    loop.insert(loop.end(), points.begin(), points.end());
    loop.push_back(points[0]);
    loop.push_back(points[1]);
    const Affine3 tilt = then(Affine3::rotate({1, 0, 0}, -60), Affine3::rotate({0, 1, 0}, 20));
    const Affine3 frame = conic ? then(Affine3::translate({0, -0.75, 0}), tilt) : tilt;
    const auto make = [&](const Affine3& m) {
        return K::make_spline_prism({loop}, K::ProfileSpline::cubic, conic ? K::ProfileSweep::conic : K::ProfileSweep::linear,
                                    conic ? 0.5 : -0.25, conic ? 1.0 : 0.25, m);
    };
    const K::SplinePrismSoA::Row p0 = make(frame);
    return {make(then(frame, Affine3::translate(shift))), {0, 0, -5}, p0.bounds.lo, p0.bounds.hi};
}
inline ShapeCase<K::SplinePrismSoA::Row> spline_prism_case(const Vec3<double>& shift = {}) {
    return curved_prism_case(false, shift);
}
inline ShapeCase<K::SplinePrismSoA::Row> conic_prism_case(const Vec3<double>& shift = {}) {
    return curved_prism_case(true, shift);
}

// A vase lathe of 6 segments, tilted towards the camera.
inline ShapeCase<K::LathePrimitive> lathe_case(const Vec3<double>& shift = {}) {
    const std::vector<std::pair<double, double>> vase = {{0, -0.8}, {0.5, -0.8}, {0.7, -0.4}, {0.8, 0.1},
                                                          {0.5, 0.5}, {0.35, 0.7}, {0.45, 0.8}};
    const Affine3 tilt = Affine3::rotate({1, 0, 0}, -30);
    const K::LathePrimitive l0 = K::make_lathe(vase, tilt);
    const K::LathePrimitive l = K::make_lathe(vase, then(tilt, Affine3::translate(shift)));
    return {l, {0, 0, -5}, l0.bounds.lo, l0.bounds.hi};
}

// A vase lathe of 5 Catmull-Rom segments (POV-Ray's cubic_spline lathe), tilted towards the
// camera; stored as Bézier segments, traced by POV-Ray as the bezier_spline lathe of the same
// float controls (bench_quadric.cpp).
inline ShapeCase<K::LathePrimitive> spline_lathe_case(const Vec3<double>& shift = {}) {
    const std::vector<std::pair<double, double>> vase = {{0.3, -1.0}, {0.5, -0.8}, {0.7, -0.4}, {0.8, 0.1},
                                                          {0.5, 0.5}, {0.35, 0.7}, {0.45, 0.8}, {0.5, 0.9}};
    const Affine3 tilt = Affine3::rotate({1, 0, 0}, -30);
    const K::LathePrimitive l0 = K::make_spline_lathe(vase, K::ProfileSpline::cubic, tilt);
    const K::LathePrimitive l = K::make_spline_lathe(vase, K::ProfileSpline::cubic, then(tilt, Affine3::translate(shift)));
    return {l, {0, 0, -5}, l0.bounds.lo, l0.bounds.hi};
}

// A vase sor (POV-Ray's surface of revolution) of 6 cubic segments, tilted towards the camera.
inline ShapeCase<K::LathePrimitive> sor_case(const Vec3<double>& shift = {}) {
    const std::vector<std::pair<double, double>> vase = {{0.3, -1.0}, {0.5, -0.8}, {0.7, -0.4}, {0.8, 0.1},
                                                          {0.5, 0.5}, {0.35, 0.7}, {0.45, 0.8}, {0.5, 0.9}};
    const Affine3 tilt = Affine3::rotate({1, 0, 0}, -30);
    const K::LathePrimitive l0 = K::make_sor(vase, false, tilt);
    const K::LathePrimitive l = K::make_sor(vase, false, then(tilt, Affine3::translate(shift)));
    return {l, {0, 0, -5}, l0.bounds.lo, l0.bounds.hi};
}

// Sphere sweeps (POV-Ray's sphere_sweep): a wavy path of 7 spheres whose radius swells and
// shrinks, tilted towards the camera; linear (6 segments), Catmull-Rom (4) and B-spline (4).
inline std::vector<std::array<double, 4>> sweep_spheres() {
    return {{-1.1, -0.6, 0.0, 0.22}, {-0.7, 0.3, 0.2, 0.3}, {-0.3, -0.2, -0.1, 0.18}, {0.0, 0.5, 0.0, 0.28},
            {0.4, -0.3, 0.2, 0.2}, {0.8, 0.4, -0.1, 0.3}, {1.1, -0.5, 0.0, 0.22}};
}
inline Affine3 sweep_tilt() { return Affine3::rotate({1, 0, 0}, -30); }
inline ShapeCase<K::SphereSweepSoA::Row> sweep_case(K::SweepSpline spline, const Vec3<double>& shift) {
    const K::SphereSweepSoA::Row r0 = K::make_sphere_sweep(sweep_spheres(), spline, sweep_tilt());
    const K::SphereSweepSoA::Row r = K::make_sphere_sweep(sweep_spheres(), spline, then(sweep_tilt(), Affine3::translate(shift)));
    return {r, {0, 0, -5}, r0.bounds.lo, r0.bounds.hi};
}
inline ShapeCase<K::SphereSweepSoA::Row> sweep_linear_case(const Vec3<double>& shift = {}) {
    return sweep_case(K::SweepSpline::linear, shift);
}
inline ShapeCase<K::SphereSweepSoA::Row> sweep_cubic_case(const Vec3<double>& shift = {}) {
    return sweep_case(K::SweepSpline::cubic, shift);
}
inline ShapeCase<K::SphereSweepSoA::Row> sweep_b_spline_case(const Vec3<double>& shift = {}) {
    return sweep_case(K::SweepSpline::b_spline, shift);
}

// A capped cylinder and a frustum (a cone from radius 0.7 to 0.25) of height 1.6, tilted so the
// wall and a cap face the camera; and a disc with a hole, tilted.
inline ShapeCase<K::CappedPrimitive> capped_case(bool cone, const Vec3<double>& shift) {
    const Affine3 tilt = then(Affine3::rotate({1, 0, 0}, -50), Affine3::rotate({0, 1, 0}, 20));
    const auto make = [&](const Affine3& m) {
        return K::make_capped({0, -0.8, 0}, {0, 0.8, 0}, 0.7, cone ? 0.25 : 0.7, false, cone, m);
    };
    const K::CappedPrimitive p0 = make(tilt);
    return {make(then(tilt, Affine3::translate(shift))), {0, 0, -5}, p0.bounds.lo, p0.bounds.hi};
}
inline ShapeCase<K::CappedPrimitive> cylinder_case(const Vec3<double>& shift = {}) { return capped_case(false, shift); }
inline ShapeCase<K::CappedPrimitive> cone_case(const Vec3<double>& shift = {}) { return capped_case(true, shift); }
struct DiscCase {
    Vec3<double> center, normal;
    double radius, hole;
};
inline ShapeCase<DiscCase> disc_case(const Vec3<double>& shift = {}) {
    const Vec3<double> n = normalize(Vec3<double>{0.3, 0.5, -0.8});
    const double e[3] = {std::sqrt(1 - n.x * n.x), std::sqrt(1 - n.y * n.y), std::sqrt(1 - n.z * n.z)};
    const Vec3<float> lo{float(-e[0]), float(-e[1]), float(-e[2])}, hi{float(e[0]), float(e[1]), float(e[2])};
    return {{shift, n, 1.0, 0.4}, {0, 0, -5}, lo, hi};
}

// POV-Ray's CSG demo: (box [-1, 1]^3 and a sphere of radius 1.35) minus three cylinders of radius
// 0.55 along the axes, turned 25 degrees about (1, 0.3, 0) (24 leaves: the box is 6 half-spaces).
inline const Affine3 kCsgDemoPlacement = Affine3::rotate({1, 0.3, 0}, 25);
inline K::CsgNode csg_demo(const Affine3& m) {
    using O = K::CsgNode::Op;
    const auto node = [](O op, std::vector<K::CsgNode> children) {
        K::CsgNode n;
        n.op = op;
        n.children = std::move(children);
        return n;
    };
    const auto cylinder = [&](const Affine3& r) {
        return K::csg_quadric(K::QuadricShape::cylinder, {0.55, 1, 0.55}, {}, then(r, m));
    };
    return node(O::difference,
                {node(O::intersection, {K::csg_box({-1, -1, -1}, {1, 1, 1}, m),
                                        K::csg_quadric(K::QuadricShape::ellipsoid, {1.35, 1.35, 1.35}, {}, m)}),
                 cylinder(Affine3::identity()), cylinder(Affine3::rotate({1, 0, 0}, 90)), cylinder(Affine3::rotate({0, 0, 1}, 90))});
}
inline ShapeCase<K::CsgPrimitive> csg_case(const Vec3<double>& shift = {}) {
    const K::CsgPrimitive c0 = K::make_csg(csg_demo(kCsgDemoPlacement));
    return {K::make_csg(csg_demo(then(kCsgDemoPlacement, Affine3::translate(shift)))), {0, 0, -5}, c0.bounds.lo, c0.bounds.hi};
}

// A blob of three spheres with a fourth, negative component denting it (threshold 0.6), turned
// 20 degrees about y.
inline ShapeCase<K::BlobPrimitive> blob_case(const Vec3<double>& shift = {}) {
    const std::vector<K::BlobComponent> comps = {
        {{-0.7, 0, 0}, 1.2, 1}, {{0.7, 0, 0}, 1.2, 1}, {{0, 0.8, 0}, 0.9, 1}, {{0, 0, -0.9}, 0.7, -1}};
    const Affine3 turn = Affine3::rotate({0, 1, 0}, 20);
    const K::BlobPrimitive b0 = K::make_blob(0.6, comps, turn);
    return {K::make_blob(0.6, comps, then(turn, Affine3::translate(shift))), {0, 0, -5}, b0.bounds.lo, b0.bounds.hi};
}
// The same components in Blinn's exponential field (radii scaled by 0.53 so one sphere is about
// the same size; threshold 0.45), which POV-Ray does not have.
inline ShapeCase<K::BlobPrimitive> blob_exp_case(const Vec3<double>& shift = {}) {
    const std::vector<K::BlobComponent> comps = {
        {{-0.7, 0, 0}, 0.64, 1}, {{0.7, 0, 0}, 0.64, 1}, {{0, 0.8, 0}, 0.48, 1}, {{0, 0, -0.9}, 0.37, -1}};
    const Affine3 turn = Affine3::rotate({0, 1, 0}, 20);
    const K::BlobPrimitive b0 = K::make_blob(0.45, comps, turn, K::BlobFieldKind::exponential);
    return {K::make_blob(0.45, comps, then(turn, Affine3::translate(shift)), K::BlobFieldKind::exponential), {0, 0, -5},
            b0.bounds.lo, b0.bounds.hi};
}
// Cylinder components: a bent bar of two cylinders and a sphere at the bend (threshold 0.5).
inline ShapeCase<K::BlobPrimitive> blob_cylinder_case(const Vec3<double>& shift = {}) {
    K::BlobComponent left{{-1.0, -0.5, 0}, 0.7, 1}, right{{1.0, -0.5, 0.2}, 0.7, 1};
    left.cylinder = true, left.end = {0, 0.6, 0};
    right.cylinder = true, right.end = {0, 0.6, 0};
    const std::vector<K::BlobComponent> comps = {left, right, {{0, 0.6, 0}, 0.8, 0.8}};
    const Affine3 turn = Affine3::rotate({0, 1, 0}, 20);
    const K::BlobPrimitive b0 = K::make_blob(0.5, comps, turn);
    return {K::make_blob(0.5, comps, then(turn, Affine3::translate(shift))), {0, 0, -5}, b0.bounds.lo, b0.bounds.hi};
}

// Kummer's quartic (16 nodes, mu^2 = 1.69): (r^2 - mu^2)^2 - lambda p q r s, the planes of a
// tetrahedron, clipped to [-2.2, 2.2]^3, scaled by 0.5 and turned.
inline ShapeCase<K::PolySoA::Row> poly4_case(const Vec3<double>& shift = {}) {
    using K::Poly3;
    const double mu2 = 1.69, lambda = (3 * mu2 - 1) / (3 - mu2), s2 = std::sqrt(2.0);
    const Poly3 one = Poly3::constant(1), x = K::poly_x(), y = K::poly_y(), z = K::poly_z();
    const Poly3 tetrahedron = (one - z - x * s2) * (one - z + x * s2) * (one + z + y * s2) * (one + z - y * s2);
    const Poly3 kummer = (K::poly_radius2() - Poly3::constant(mu2)).pow(2) - tetrahedron * lambda;
    const Affine3 m = then(then(Affine3::scale({0.5, 0.5, 0.5}), Affine3::rotate({0, 1, 0.3}, 20)), Affine3::translate(shift));
    const auto row = K::make_poly(4, kummer.coefficients(4), {-2.2, -2.2, -2.2}, {2.2, 2.2, 2.2}, m);
    const auto row0 = K::make_poly(4, kummer.coefficients(4), {-2.2, -2.2, -2.2}, {2.2, 2.2, 2.2},
                                   then(Affine3::scale({0.5, 0.5, 0.5}), Affine3::rotate({0, 1, 0.3}, 20)));
    return {row, {0, 0, -5}, row0.bounds.lo, row0.bounds.hi};
}
// Barth's sextic (65 nodes): 4 (p^2 x^2 - y^2)(p^2 y^2 - z^2)(p^2 z^2 - x^2) - (1 + 2p)(r^2 - 1)^2,
// p the golden ratio, clipped to [-1.5, 1.5]^3, scaled by 0.7 and turned.
inline ShapeCase<K::PolySoA::Row> poly6_case(const Vec3<double>& shift = {}) {
    using K::Poly3;
    const double phi = (1 + std::sqrt(5.0)) / 2, p2 = phi * phi;
    const Poly3 x2 = K::poly_x().pow(2), y2 = K::poly_y().pow(2), z2 = K::poly_z().pow(2);
    const Poly3 barth = (x2 * p2 - y2) * (y2 * p2 - z2) * (z2 * p2 - x2) * 4.0 -
                        (K::poly_radius2() - Poly3::constant(1)).pow(2) * (1 + 2 * phi);
    const Affine3 place = then(Affine3::scale({0.7, 0.7, 0.7}), Affine3::rotate({1, 1, 0}, 15));
    const auto row = K::make_poly(6, barth.coefficients(6), {-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5},
                                  then(place, Affine3::translate(shift)));
    const auto row0 = K::make_poly(6, barth.coefficients(6), {-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}, place);
    return {row, {0, 0, -5}, row0.bounds.lo, row0.bounds.hi};
}
// Chmutov's octic T8(x) + T8(y) + T8(z) = 0 in [-1, 1]^3, scaled by 0.8 and turned.
inline ShapeCase<K::PolySoA::Row> poly8_case(const Vec3<double>& shift = {}) {
    using K::Poly3;
    const auto t8 = [](const Poly3& v) {  // the Chebyshev polynomial 128 v^8 - 256 v^6 + 160 v^4 - 32 v^2 + 1
        return v.pow(8) * 128.0 - v.pow(6) * 256.0 + v.pow(4) * 160.0 - v.pow(2) * 32.0 + Poly3::constant(1);
    };
    const Poly3 chmutov = t8(K::poly_x()) + t8(K::poly_y()) + t8(K::poly_z());
    const Affine3 place = then(Affine3::scale({0.8, 0.8, 0.8}), Affine3::rotate({1, 0.5, 0}, 25));
    const auto row = K::make_poly(8, chmutov.coefficients(8), {-1, -1, -1}, {1, 1, 1}, then(place, Affine3::translate(shift)));
    const auto row0 = K::make_poly(8, chmutov.coefficients(8), {-1, -1, -1}, {1, 1, 1}, place);
    return {row, {0, 0, -5}, row0.bounds.lo, row0.bounds.hi};
}
// The copies every ray is tested against. Staggered (the default): copy k is the case's object
// moved kCopyStep * copy_rank(k) along the view direction (eye to box centre), so no two copies
// give a ray exactly the same distance (1e-4 is ~200 ulp of t ~ 5) and a hit ray finds a nearer
// hit at 5 of its 16 tests (ranks 8, 15, 6, 13, 4, ...: new minima at k = 0, 2, 4, 6, 8), as
// closest-hit tests of distinct primitives do. Coincident: every copy the same object, so every
// test after a ray's first hit is an exact tie and runs closer_than's integer tie-break, the rare
// path of real scenes (coincident surfaces, shared edges); kept as the `_coincident` entries, the
// earlier configuration of the shape benchmarks. The hit rates of the two agree
// to the hundredth (the rays are framed on the unshifted object).
enum class Copies { staggered, coincident };
inline constexpr double kCopyStep = 1e-4;
inline int copy_rank(std::size_t k) noexcept { return static_cast<int>((7 * k + 8) % 16); }
template <class Case>
Vec3<double> copy_shift(const Case& c, std::size_t k) {
    const Vec3<float> view = normalize((c.lo + c.hi) * 0.5f - c.eye);
    const double step = kCopyStep * copy_rank(k);
    return {view.x * step, view.y * step, view.z * step};
}
// The case's copy k, built by `make(shift)` (one of the *_case functions).
template <class Make>
auto case_copy(Make&& make, std::size_t k, Copies copies) {
    return copies == Copies::coincident ? make(Vec3<double>{}) : make(copy_shift(make(Vec3<double>{}), k));
}

template <class V, RaySet S, Copies C>
void shapes_ellipsoid(benchmark::State& state) {
    const auto c = ellipsoid_case();
    lanecast::ClosedQuadricSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) K::store_closed_quadric(table, k, case_copy(ellipsoid_case, k, C).prim, 0);
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, 1);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        K::EllipsoidKind::intersect(table, k, 4, ray, hit);
    });
}

template <class V, RaySet S, Copies C>
void shapes_clipped(benchmark::State& state) {
    const auto c = clipped_case();
    lanecast::ClippedQuadricSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) K::store_clipped_quadric(table, k, case_copy(clipped_case, k, C).prim, 0);
    // The cylinder's box is as wide as the cylinder, so only its y slab is left (clip_rows == 1):
    // the scene compiler files it under SlabClippedQuadricKind, and so does this benchmark.
    if (c.prim.clip_rows != 1) state.SkipWithError("the clipped cylinder should keep one clip row");
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, 4);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        K::SlabClippedQuadricKind::intersect(table, k, 5, ray, hit);
    });
}

template <class V, RaySet S, Copies C>
void shapes_general(benchmark::State& state) {
    const auto c = general_case();
    lanecast::QuadricSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) K::store_quadric(table, k, case_copy(general_case, k, C).prim, 0);
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, 2);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        K::QuadricKind::intersect(table, k, 3, ray, hit);
    });
}

template <class V, RaySet S, K::QuarticSolver Solver, Copies C>
void shapes_torus(benchmark::State& state) {
    const auto c = torus_case();
    lanecast::TorusSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) K::store_torus(table, k, case_copy(torus_case, k, C).prim, 0);
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, 3);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        K::intersect_torus<Solver>(ray, table, k, 5, hit);
    });
}

template <class V, RaySet S, Copies C>
void shapes_csg(benchmark::State& state) {
    const auto c = csg_case();
    std::vector<K::CsgPrimitive> copies;
    for (std::size_t k = 0; k < kCopies; ++k) copies.push_back(case_copy(csg_case, k, C).prim);
    const lanecast::CsgSoA table = K::csg_table(copies, std::vector<std::int32_t>(kCopies, 0));
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, 9);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        K::CsgKind::intersect(table, k, 10, ray, hit);
    });
}

// A plate (a thin box) perforated by n x n spheres, one difference of n^2 + 1 leaves, seen
// face-on: a ray meets the few holes near it, so its cost should stay flat as n^2 grows.
inline K::CsgPrimitive csg_plate(int n) {
    const double step = 2.0 / n;  // the holes (radius 0.4 step) go through the plate (0.6 step thick)
    std::vector<K::CsgNode> children{K::csg_box({-1, -1, -0.3 * step}, {1, 1, 0.3 * step}, Affine3::identity())};
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            children.push_back(K::csg_quadric(K::QuadricShape::ellipsoid, {0.4 * step, 0.4 * step, 0.4 * step}, {},
                                              Affine3::translate({-1 + step * (i + 0.5), -1 + step * (j + 0.5), 0})));
    K::CsgNode d;
    d.op = K::CsgNode::Op::difference;
    d.children = std::move(children);
    return K::make_csg(d);
}
template <class V, RaySet S, int N>
void shapes_csg_plate(benchmark::State& state) {
    const K::CsgPrimitive p = csg_plate(N);
    const lanecast::CsgSoA table = K::csg_table({p}, {0});
    const RaySoA rays = shape_rays(S, {0.1f, 0.2f, -5}, p.bounds.lo, p.bounds.hi, 29);
    std::size_t hits = 0;
    for (auto _ : state) {
        for (std::size_t i = 0; i < lanecast::bench_shapes::kRays; i += simd::width_v<V>) {
            const RayPacket<V> ray = load_rays<V>(rays, i);
            HitPacket<V> hit = no_hit(ray);
            K::CsgKind::intersect(table, 0, 10, ray, hit);
            hits += static_cast<std::size_t>(simd::count(hit_lanes(hit)));
            benchmark::DoNotOptimize(hit.t);
        }
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * lanecast::bench_shapes::kRays));
    state.counters["hit_rate"] = double(hits) / double(state.iterations() * lanecast::bench_shapes::kRays);
    state.counters["leaves"] = double(N * N + 1);
}

// Each copy a row of the capped kind's table (the kernel reads one row per test).
template <class V, RaySet S, Copies C, class Kind, auto Make, std::uint32_t Seed>
void shapes_capped(benchmark::State& state) {
    const auto c = Make(Vec3<double>{});
    typename Kind::Table table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) table.set(k, K::capped_row(case_copy(Make, k, C).prim), 0);
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, Seed);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        Kind::intersect(table, k, 16, ray, hit);
    });
}
template <class V, RaySet S, Copies C>
void shapes_disc(benchmark::State& state) {
    const auto c = disc_case();
    lanecast::DiscSoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) {
        const DiscCase d = case_copy(disc_case, k, C).prim;
        lanecast::DiscSoA::Row r;
        r.center = {float(d.center.x), float(d.center.y), float(d.center.z)};
        r.normal = {float(d.normal.x), float(d.normal.y), float(d.normal.z)};
        r.radius2 = float(d.radius * d.radius), r.hole2 = float(d.hole * d.hole);
        table.set(k, r, 0);
    }
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, 18);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        K::DiscKind::intersect(table, k, 17, ray, hit);
    });
}

// A case whose primitives a table builder lays out (polygon, prism, lathe: each keeps an edge or
// segment list): the copies built by Make, laid out by Table, tested as Kind with kind id Id.
template <class V, RaySet S, Copies C, class Kind, auto Make, auto Table, std::uint32_t Seed, std::int32_t Id>
void shapes_built(benchmark::State& state) {
    const auto c = Make(Vec3<double>{});
    std::vector<decltype(c.prim)> copies;
    for (std::size_t k = 0; k < kCopies; ++k) copies.push_back(case_copy(Make, k, C).prim);
    const typename Kind::Table table = Table(copies, std::vector<std::int32_t>(kCopies, 0));
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, Seed);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        Kind::intersect(table, k, Id, ray, hit);
    });
}
template <class V, RaySet S, Copies C>
void shapes_polygon(benchmark::State& state) {
    shapes_built<V, S, C, K::PolygonKind, &polygon_case, &K::polygon_table, 6, 7>(state);
}
template <class V, RaySet S, Copies C>
void shapes_prism(benchmark::State& state) {
    shapes_built<V, S, C, K::PrismKind, &prism_case, &K::prism_table, 7, 8>(state);
}
template <class V, RaySet S, Copies C>
void shapes_spline_prism(benchmark::State& state) {
    shapes_built<V, S, C, K::SplinePrismKind, &spline_prism_case, &K::spline_prism_table, 23, 20>(state);
}
template <class V, RaySet S, Copies C>
void shapes_conic_prism(benchmark::State& state) {
    shapes_built<V, S, C, K::SplinePrismKind, &conic_prism_case, &K::spline_prism_table, 24, 20>(state);
}
template <class V, RaySet S, Copies C>
void shapes_lathe(benchmark::State& state) {
    shapes_built<V, S, C, K::LatheKind, &lathe_case, &K::lathe_table, 8, 9>(state);
}
template <class V, RaySet S, Copies C>
void shapes_spline_lathe(benchmark::State& state) {
    shapes_built<V, S, C, K::LatheKind, &spline_lathe_case, &K::lathe_table, 25, 9>(state);
}
template <class V, RaySet S, Copies C>
void shapes_sor(benchmark::State& state) {
    shapes_built<V, S, C, K::LatheKind, &sor_case, &K::lathe_table, 19, 9>(state);
}
template <class V, RaySet S, Copies C, auto Make, std::uint32_t Seed>
void shapes_sweep(benchmark::State& state) {
    shapes_built<V, S, C, K::SphereSweepKind, Make, &K::sphere_sweep_table, Seed, 21>(state);
}
template <class V, RaySet S, Copies C>
void shapes_blob(benchmark::State& state) {
    shapes_built<V, S, C, K::BlobKind, &blob_case, &K::blob_table, 10, 11>(state);
}
template <class V, RaySet S, Copies C>
void shapes_blob_exp(benchmark::State& state) {
    shapes_built<V, S, C, K::BlobKind, &blob_exp_case, &K::blob_table, 10, 11>(state);
}
template <class V, RaySet S, Copies C>
void shapes_blob_cylinder(benchmark::State& state) {
    shapes_built<V, S, C, K::BlobKind, &blob_cylinder_case, &K::blob_table, 10, 11>(state);
}

template <class V, RaySet S, Copies C, auto Make, std::uint32_t Seed>
void shapes_poly(benchmark::State& state) {
    const auto c = Make(Vec3<double>{});
    lanecast::PolySoA table;
    table.resize(kCopies);
    for (std::size_t k = 0; k < kCopies; ++k) table.set(k, case_copy(Make, k, C).prim, 0);
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, Seed);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        K::PolyKind::intersect(table, k, 14, ray, hit);
    });
}
// A bicubic patch: a dome with a twisted rim (no two control rows alike), turned so its
// silhouette crosses the window; the rows lanecast intersects directly (patch_rows), and
// POV-Ray's bicubic_patch of the same (float) points (bench_quadric.cpp).
struct PatchCase {
    K::PatchControlPoints points;
    std::vector<lanecast::PatchSoA::Row> rows;
};
inline ShapeCase<PatchCase> patch_case(const Vec3<double>& shift = {}) {
    K::PatchControlPoints p;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const double x = (i - 1.5) / 1.5, y = (j - 1.5) / 1.5;
            const double rim = (i == 0 || i == 3) + (j == 0 || j == 3);
            p[4 * j + i] = {x, y, double(float(-1.1 + 0.55 * rim + 0.25 * x * y))};
        }
    const Affine3 turn = Affine3::rotate({1, 0.5, 0}, 35);
    for (auto& q : p) q = Vec3<double>{double(float(q.x)), double(float(q.y)), double(float(q.z))};
    const auto rows0 = K::patch_rows(p, turn);
    lanecast::Bounds3f b;
    for (const auto& r : rows0) b.extend(r.bounds);
    return {{p, K::patch_rows(p, then(turn, Affine3::translate(shift)))}, {0, 0, -5}, b.lo, b.hi};
}

// Each copy's rows, tested one after another (a patch's own loop, as a BVH leaf of its rows).
template <class V, RaySet S, Copies C>
void shapes_patch(benchmark::State& state) {
    const auto c = patch_case();
    std::vector<lanecast::PatchSoA::Row> rows;
    std::vector<std::size_t> begin;
    for (std::size_t k = 0; k < kCopies; ++k) {
        begin.push_back(rows.size());
        const auto copy = case_copy(patch_case, k, C).prim.rows;
        rows.insert(rows.end(), copy.begin(), copy.end());
    }
    begin.push_back(rows.size());
    lanecast::PatchSoA table;
    table.resize(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) table.set(i, rows[i], 0);
    state.counters["rows"] = static_cast<double>(c.prim.rows.size());
    const RaySoA rays = shape_rays(S, c.eye, c.lo, c.hi, 15);
    run_rays<V>(state, rays, [&](std::size_t k, const RayPacket<V>& ray, HitPacket<V>& hit) {
        for (std::size_t i = begin[k]; i < begin[k + 1]; ++i) K::PatchKind::intersect(table, i, 15, ray, hit);
    });
}
// Each shape at every lane type: float (the scalar fallback), floatv (8 lanes, AVX2), floatv_pair
// (two floatv packets in lockstep) and, compiled for x86-64-v4 (bench_shapes_avx512), floatv16
// (16 lanes, AVX-512) and floatv16_pair (soa/lanes.hpp).
template <RaySet S, Copies C>
void register_set(const std::string& tag, const std::string& set, const std::string& suffix) {
    const auto lane_types = [&](const std::string& name, auto fn_of) {
        const auto reg = [&](const std::string& lanes, void (*fn)(benchmark::State&)) {
            benchmark::RegisterBenchmark((name + "/" + lanes + "/" + set + "/" + tag).c_str(), fn);
        };
        reg("float", fn_of(std::type_identity<float>{}));
        reg("floatv", fn_of(std::type_identity<simd::floatv>{}));
        reg("floatv_pair", fn_of(std::type_identity<simd::floatv_pair>{}));
#if LANECAST_HAS_LANES16
        reg("floatv16", fn_of(std::type_identity<simd::floatv16>{}));
        reg("floatv16_pair", fn_of(std::type_identity<simd::floatv16_pair>{}));
#endif
    };
    using K::QuarticSolver;
    lane_types("ellipsoid" + suffix, [](auto v) { return &shapes_ellipsoid<typename decltype(v)::type, S, C>; });
    lane_types("general" + suffix, [](auto v) { return &shapes_general<typename decltype(v)::type, S, C>; });
    lane_types("clipped" + suffix, [](auto v) { return &shapes_clipped<typename decltype(v)::type, S, C>; });
    lane_types("torus_isolate" + suffix,
               [](auto v) { return &shapes_torus<typename decltype(v)::type, S, QuarticSolver::isolate, C>; });
    lane_types("polygon" + suffix, [](auto v) { return &shapes_polygon<typename decltype(v)::type, S, C>; });
    lane_types("prism" + suffix, [](auto v) { return &shapes_prism<typename decltype(v)::type, S, C>; });
    lane_types("spline_prism" + suffix, [](auto v) { return &shapes_spline_prism<typename decltype(v)::type, S, C>; });
    lane_types("conic_prism" + suffix, [](auto v) { return &shapes_conic_prism<typename decltype(v)::type, S, C>; });
    lane_types("lathe" + suffix, [](auto v) { return &shapes_lathe<typename decltype(v)::type, S, C>; });
    lane_types("spline_lathe" + suffix, [](auto v) { return &shapes_spline_lathe<typename decltype(v)::type, S, C>; });
    lane_types("sor" + suffix, [](auto v) { return &shapes_sor<typename decltype(v)::type, S, C>; });
    lane_types("sweep_linear" + suffix,
               [](auto v) { return &shapes_sweep<typename decltype(v)::type, S, C, &sweep_linear_case, 26>; });
    lane_types("sweep_cubic" + suffix,
               [](auto v) { return &shapes_sweep<typename decltype(v)::type, S, C, &sweep_cubic_case, 27>; });
    lane_types("sweep_b_spline" + suffix,
               [](auto v) { return &shapes_sweep<typename decltype(v)::type, S, C, &sweep_b_spline_case, 28>; });
    lane_types("csg" + suffix, [](auto v) { return &shapes_csg<typename decltype(v)::type, S, C>; });
    lane_types("blob" + suffix, [](auto v) { return &shapes_blob<typename decltype(v)::type, S, C>; });
    lane_types("blob_exp" + suffix, [](auto v) { return &shapes_blob_exp<typename decltype(v)::type, S, C>; });
    lane_types("blob_cylinder" + suffix, [](auto v) { return &shapes_blob_cylinder<typename decltype(v)::type, S, C>; });
    lane_types("poly4" + suffix, [](auto v) { return &shapes_poly<typename decltype(v)::type, S, C, &poly4_case, 12>; });
    lane_types("poly6" + suffix, [](auto v) { return &shapes_poly<typename decltype(v)::type, S, C, &poly6_case, 13>; });
    lane_types("poly8" + suffix, [](auto v) { return &shapes_poly<typename decltype(v)::type, S, C, &poly8_case, 14>; });
    lane_types("patch" + suffix, [](auto v) { return &shapes_patch<typename decltype(v)::type, S, C>; });
    lane_types("cylinder" + suffix, [](auto v) {
        return &shapes_capped<typename decltype(v)::type, S, C, K::CylinderKind, &cylinder_case, 16>;
    });
    lane_types("cone" + suffix, [](auto v) { return &shapes_capped<typename decltype(v)::type, S, C, K::ConeKind, &cone_case, 17>; });
    lane_types("disc" + suffix, [](auto v) { return &shapes_disc<typename decltype(v)::type, S, C>; });
    if (C == Copies::coincident) return;
    if (S == RaySet::image) {
        lane_types("csg_plate_16", [](auto v) { return &shapes_csg_plate<typename decltype(v)::type, S, 4>; });
        lane_types("csg_plate_256", [](auto v) { return &shapes_csg_plate<typename decltype(v)::type, S, 16>; });
        lane_types("csg_plate_4096", [](auto v) { return &shapes_csg_plate<typename decltype(v)::type, S, 64>; });
    }
    lane_types("torus_ferrari", [](auto v) { return &shapes_torus<typename decltype(v)::type, S, QuarticSolver::ferrari, C>; });
}

int register_shapes(const std::string& tag) {
    register_set<RaySet::scattered, Copies::staggered>(tag, "scattered", "");
    register_set<RaySet::image, Copies::staggered>(tag, "image", "");
    register_set<RaySet::image, Copies::coincident>(tag, "image", "_coincident");
    return 0;
}

}  // namespace
