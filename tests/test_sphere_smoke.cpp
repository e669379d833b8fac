#include "src/geometry/registry.hpp"
#include "src/scene/compiled_scene.hpp"
#include <doctest/doctest.h>
using namespace lanecast;
TEST_CASE_TEMPLATE("intersect_sphere: smoke", V, float, double, simd::floatv) {
    RayPacket<V> ray{{V(0), V(0), V(-5)}, {V(0), V(0), V(1)}, V(0), V(1e30)};
    HitPacket<V> h = no_hit(ray);
    intersect_sphere(ray, Vec3<V>(V(0), V(0), V(0)), V(1), simd::index_of<V>(3), 0, h);
    CHECK(simd::get(h.t, 0) == doctest::Approx(4.0));
    CHECK(simd::all(hit_lanes(h)));
}
