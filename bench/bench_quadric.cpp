// SPDX-License-Identifier: Apache-2.0
// bench/bench_quadric.cpp — the bench_shapes program: quadric, torus, polygon and prism kernels,
// scalar float vs 8-wide SIMD, and each quartic solver. items/s = ray-primitive tests per second, so
// 1e9 / (items/s) is the ns per test to compare with POV-Ray's cost per ray-object pair
// (bench/povray_side_by_side.sh measures both in one run; docs/performance.md has the figures).
//
// Set-up mirrors POV-Ray's: rays aimed into the object's bounding box (bench_shapes_common.hpp:
// a scattered set and a camera-image set, hit_rate counter), K copies of the object, every ray
// against every copy (no BVH), closest-hit bookkeeping included. Entries are tagged "now"; to
// compare with an older kernel, build this file at that commit into the same run's binary list
// (the kernels are included through the namespace alias K of bench_shapes_cases.hpp).
//
// `bench_shapes --write-pov DIR` runs no benchmark: it writes POV-Ray 3.7 scenes of the image set
// instead (DIR/<shape>_K1.pov and DIR/<shape>_K<N>.pov: N copies staggered as
// the benchmarks' (copy_shift; copies 16 and later repeat the first 16's shifts), no light,
// ambient-only finish) and prints one line per shape, "<shape> <N> <benchmark prefix>", for
// bench/povray_side_by_side.sh. The camera is image_window's (the same rays: POV's pixel (i, j)
// of a 64 x 64 render is lanecast's image-set ray, up to order), and each object is written from
// the primitive lanecast builds (transformed coefficients, clip rows, torus frame), not from its
// parameters, so POV traces the kernels' geometry; the cases come from bench_shapes_cases.hpp's
// *_case() functions, which the benchmarks use too. The side-by-side script compares both hit
// rates as the check that POV's reading of that geometry matches.
#include "src/geometry/blob.hpp"
#include "src/geometry/cone.hpp"
#include "src/geometry/cylinder.hpp"
#include "src/geometry/disc.hpp"
#include "src/geometry/csg.hpp"
#include "src/geometry/lathe.hpp"
#include "src/geometry/sor.hpp"
#include "src/geometry/sphere_sweep.hpp"
#include "src/geometry/spline_prism.hpp"
#include "src/geometry/patch.hpp"
#include "src/geometry/poly.hpp"
#include "src/geometry/poly_algebra.hpp"
#include "src/geometry/polygon.hpp"
#include "src/geometry/prism.hpp"
#include "src/geometry/quadric.hpp"
#include "src/geometry/torus.hpp"

namespace K = lanecast;
#include "bench/bench_shapes_cases.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace {

const int kRegistered = register_shapes("now");

constexpr int kPovQuadricCopies = 33;
constexpr int kPovTorusCopies = 17;
constexpr int kPovPolyCopies = 5;  // POV-Ray's poly costs microseconds a test: 5 copies time it well

std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
// Appended piece by piece: `"<" + std::string` trips GCC 12's -Wrestrict false positive (PR 105329).
std::string vec(const Vec3<double>& v) {
    std::string s = "<";
    s += num(v.x);
    s += ", ";
    s += num(v.y);
    s += ", ";
    s += num(v.z);
    s += ">";
    return s;
}
Vec3<double> to_double(const Vec3<float>& v) { return {v.x, v.y, v.z}; }

// POV's `matrix <...>` of an Affine3 (POV multiplies row vectors: its row i is our column i).
std::string pov_matrix(const Affine3& a) {
    std::string s = "matrix <";
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) s += num(a.m[r][c]) + (c == 3 && r == 2 ? ">" : ", ");
    return s;
}
bool is_diagonal(const Affine3& a) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            if (r != c && a.m[r][c] != 0) return false;
    return true;
}
std::string translated(const Vec3<double>& c) {
    return c.x == 0 && c.y == 0 && c.z == 0 ? "" : " translate " + vec(c);
}

// The quadric lanecast stores: world-space coefficients about `center`, clip rows mapping local
// points (world - center) into the clip box's [-1, 1]^3 frame.
std::string pov_quadric(const K::QuadricPrimitive& q) {
    const auto& f = q.form;
    std::string s = "quadric { <" + num(f[0]) + ", " + num(f[1]) + ", " + num(f[2]) + ">, <" + num(f[3]) + ", " +
                    num(f[4]) + ", " + num(f[5]) + ">, <" + num(f[6]) + ", " + num(f[7]) + ", " + num(f[8]) +
                    ">, " + num(f[9]);
    if (q.clipped) {
        const Affine3 box_to_local = Affine3::from_rows(q.clip).inverse();
        if (is_diagonal(box_to_local))
            s += " clipped_by { box { " + vec(box_to_local.point({-1, -1, -1})) + ", " +
                 vec(box_to_local.point({1, 1, 1})) + " } }";
        else
            s += " clipped_by { box { <-1, -1, -1>, <1, 1, 1> " + pov_matrix(box_to_local) + " } }";
    }
    return s + translated(q.center);
}

// The torus lanecast stores: x = to_unit (world - center) lies on the unit torus with tube rho.
std::string pov_torus(const K::TorusPrimitive& t) {
    const Affine3& l = t.to_unit;
    if (is_diagonal(l) && l.m[0][0] == l.m[1][1] && l.m[1][1] == l.m[2][2] && l.m[0][0] > 0)
        return "torus { " + num(1 / l.m[0][0]) + ", " + num(t.rho / l.m[0][0]) + translated(t.center);
    return "torus { 1, " + num(t.rho) + " " + pov_matrix(l.inverse()) + translated(t.center);
}

// The polygon lanecast stores: each loop's vertices rebuilt from the edge starts in the polygon's
// frame (origin + x0 u + y0 v, the float-rounded values the kernel compares), each loop closed by
// repeating its first vertex (POV's convention for several loops in one polygon).
std::string pov_polygon(const K::PolygonPrimitive& p) {
    std::vector<Vec3<double>> points;
    std::size_t e = 0;
    for (const std::size_t n : p.loop_sizes) {
        const std::size_t first = e;
        for (std::size_t k = 0; k < n; ++k, ++e) points.push_back(p.origin + p.u * p.edges[e].x0 + p.v * p.edges[e].y0);
        points.push_back(p.origin + p.u * p.edges[first].x0 + p.v * p.edges[first].y0);
    }
    std::string s = "polygon { " + std::to_string(points.size());
    for (const Vec3<double>& q : points) s += ", " + vec(q);
    return s;
}

// The prism lanecast stores: POV's linear prism of the same profile (edge starts, each loop
// closed by repeating its first point) and heights, placed by the inverse of the stored frame.
std::string pov_prism(const K::PrismPrimitive& p) {
    std::string pts;
    std::size_t e = 0, n_points = 0;
    for (const std::size_t n : p.loop_sizes) {
        const std::size_t first = e;
        for (std::size_t k = 0; k < n; ++k, ++e, ++n_points) pts += ", <" + num(p.edges[e].x0) + ", " + num(p.edges[e].z0) + ">";
        pts += ", <" + num(p.edges[first].x0) + ", " + num(p.edges[first].z0) + ">";
        ++n_points;
    }
    return "prism { linear_sweep linear_spline " + num(p.y_lo) + ", " + num(p.y_hi) + ", " + std::to_string(n_points) + pts +
           " " + pov_matrix(p.to_object.inverse()) + translated(p.center);
}

// The curved prism lanecast stores: POV's bezier_spline prism of the same (float) control points,
// conic_sweep where it is conic, placed by the inverse of the stored frame.
std::string pov_spline_prism(const K::SplinePrismSoA::Row& p) {
    std::string pts;
    for (const auto& seg : p.segments)
        for (int k = 0; k < 4; ++k) pts += ", <" + num(seg.x[k]) + ", " + num(seg.z[k]) + ">";
    Affine3 to_object;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) to_object.m[r][c] = p.rows[std::size_t(3 * r + c)];
    return std::string("prism { bezier_spline ") + (p.conic ? "conic_sweep " : "linear_sweep ") + num(p.y_lo) + ", " +
           num(p.y_hi) + ", " + std::to_string(4 * p.segments.size()) + pts + " " + pov_matrix(to_object.inverse()) +
           translated({p.center.x, p.center.y, p.center.z});
}

// The lathe lanecast stores: POV's linear-spline lathe of the profile (the float-rounded points
// the segments were built from), placed by the inverse of the stored frame.
std::string pov_lathe(const K::LathePrimitive& l) {
    std::string s = "lathe { linear_spline " + std::to_string(l.profile.size());
    for (const auto& [r, y] : l.profile) s += ", <" + num(double(float(r))) + ", " + num(double(float(y))) + ">";
    return s + " " + pov_matrix(l.to_object.inverse()) + translated(l.center);
}

// A spline lathe lanecast stores: POV's bezier_spline lathe of the same float controls, placed by
// the inverse of the stored frame.
std::string pov_spline_lathe(const K::LathePrimitive& l) {
    std::string pts;
    for (const auto& g : l.segments)
        for (int k = 0; k < 4; ++k) pts += ", <" + num(double(g.ctrl_r[k])) + ", " + num(double(g.ctrl_y[k])) + ">";
    return "lathe { bezier_spline " + std::to_string(4 * l.segments.size()) + pts + " " + pov_matrix(l.to_object.inverse()) +
           translated(l.center);
}

// The sor lanecast stores: POV's sor of the same (float-rounded) points, placed by the inverse of
// the stored frame.
std::string pov_sor(const K::LathePrimitive& l) {
    std::string s = "sor { " + std::to_string(l.profile.size());
    for (const auto& [r, y] : l.profile) s += ", <" + num(double(float(r))) + ", " + num(double(float(y))) + ">";
    return s + " " + pov_matrix(l.to_object.inverse()) + translated(l.center);
}

// A sphere sweep lanecast builds: POV's sphere_sweep of the same spheres and spline, placed by
// the same transform.
std::string pov_sphere_sweep(K::SweepSpline spline, const Affine3& placement) {
    const auto spheres = sweep_spheres();
    const char* kind = spline == K::SweepSpline::linear ? "linear_spline" : spline == K::SweepSpline::cubic ? "cubic_spline" : "b_spline";
    std::string s = std::string("sphere_sweep { ") + kind + " " + std::to_string(spheres.size());
    for (const auto& b : spheres) s += ", <" + num(b[0]) + ", " + num(b[1]) + ", " + num(b[2]) + ">, " + num(b[3]);
    return s + " " + pov_matrix(placement);
}

// The CSG demo as a POV-Ray user writes it (native box, sphere and capped cylinders reaching past
// the box: inside the intersection the same solid as lanecast's infinite quadric cylinders).
std::string pov_csg_demo(const Affine3& placement) {
    return "difference { intersection { box { <-1, -1, -1>, <1, 1, 1> } sphere { <0, 0, 0>, 1.35 } }"
           " cylinder { <0, -2, 0>, <0, 2, 0>, 0.55 } cylinder { <0, 0, -2>, <0, 0, 2>, 0.55 }"
           " cylinder { <-2, 0, 0>, <2, 0, 0>, 0.55 } " + pov_matrix(placement);
}

// The blob lanecast stores: POV's blob of the same components (POV-Ray's field is lanecast's,
// strength (1 - d^2 / r^2)^2), placed by the inverse of the stored frame.
std::string pov_blob(const K::BlobPrimitive& b) {
    std::string s = "blob { threshold " + num(double(float(b.threshold)));
    const auto stored = [](const Vec3<double>& v) { return Vec3<double>{double(float(v.x)), double(float(v.y)), double(float(v.z))}; };
    for (const K::BlobComponent& c : b.components) {
        // The radius lanecast uses: 1 / sqrt of the stored float 1 / r^2; a cylinder's end as the
        // stored start plus the stored axis.
        const std::string tail = num(1 / std::sqrt(double(float(1 / (c.radius * c.radius))))) + ", strength " +
                                 num(double(float(c.strength))) + " }";
        if (c.cylinder)
            s += " cylinder { " + vec(stored(c.center)) + ", " + vec(stored(c.center) + stored(c.end - c.center)) + ", " + tail;
        else
            s += " sphere { " + vec(stored(c.center)) + ", " + tail;
    }
    return s + " " + pov_matrix(b.to_object.inverse()) + translated(b.center);
}

// The poly lanecast stores: POV's poly of the same (float) coefficients, clipped by the same
// box, placed by the inverse of the stored frame; degree 4 is POV-Ray's closed-form quartic solver
// (its default), higher degrees its Sturm sequences (its only choice there).
std::string pov_poly(const K::PolySoA::Row& r) {
    std::string s = "poly { " + std::to_string(r.degree) + ", <";
    for (std::size_t k = 0; k < r.coefficients.size(); ++k) s += (k ? ", " : "") + num(double(r.coefficients[k]));
    s += "> clipped_by { box { " + vec(to_double(r.box_lo)) + ", " + vec(to_double(r.box_hi)) + " } } bounded_by { clipped_by }";
    Affine3 to_object = Affine3::identity();
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) to_object.m[a][b] = double(r.rows[3 * a + b]);
    return s + " " + pov_matrix(to_object.inverse()) + translated(to_double(r.center));
}

// The patch lanecast intersects: POV-Ray's bicubic_patch type 1 (its sub-patches kept in memory)
// of the same points, placed by the same turn; POV-Ray subdivides it u_steps and v_steps times
// (2^3 = 8 cells a side, its documentation's usual value) into triangles with interpolated
// normals, flatness 0 (subdivide always).
std::string pov_patch(const PatchCase& c, const Affine3& placement) {
    std::string s = "bicubic_patch { type 1 flatness 0 u_steps 3 v_steps 3";
    for (std::size_t k = 0; k < 16; ++k) s += (k ? ", " : " ") + vec(c.points[k]);
    return s + " " + pov_matrix(placement);
}

// The cylinder or cone lanecast stores: POV-Ray's of the canonical frustum (radius 1 at y = 0,
// 1 + slope at y = 1), placed by the inverse of the stored frame.
std::string pov_capped(const K::CappedPrimitive& p) {
    std::string s = p.cone ? "cone { <0, 0, 0>, 1, <0, 1, 0>, " + num(double(float(1 + p.slope)))
                           : std::string("cylinder { <0, 0, 0>, <0, 1, 0>, 1");
    return s + " " + pov_matrix(p.to_object.inverse()) + translated(p.center);
}
// The disc: POV-Ray's disc of the same centre, normal and radii.
std::string pov_disc(const DiscCase& d) {
    return "disc { " + vec(d.center) + ", " + vec(d.normal) + ", " + num(d.radius) + ", " + num(d.hole);
}

struct PovCase {
    std::string shape, bench_prefix;
    int copies;
    Vec3<float> eye, lo, hi;  // shape_rays' image-set arguments
    std::string object;       // POV object, its closing brace left off (the texture goes there)
    std::vector<Vec3<double>> shifts;  // copy k's staggered shift (bench_shapes_cases.hpp copy_shift)
};

// The image-set cases of bench_shapes_cases.hpp (the same primitives and framing).
std::vector<PovCase> pov_cases() {
    std::vector<PovCase> cases;
    const auto shifts = [](const auto& c, int copies) {
        std::vector<Vec3<double>> v;
        for (int k = 0; k < copies; ++k) v.push_back(copy_shift(c, static_cast<std::size_t>(k)));
        return v;
    };
    const auto quadric = [&](const char* shape, const ShapeCase<K::QuadricPrimitive>& c) {
        cases.push_back({shape, shape, kPovQuadricCopies, c.eye, c.lo, c.hi, pov_quadric(c.prim),
                         shifts(c, kPovQuadricCopies)});
    };
    quadric("ellipsoid", ellipsoid_case());
    quadric("general", general_case());
    quadric("clipped", clipped_case());
    const ShapeCase<K::TorusPrimitive> t = torus_case();
    cases.push_back({"torus", "torus_isolate", kPovTorusCopies, t.eye, t.lo, t.hi, pov_torus(t.prim),
                     shifts(t, kPovTorusCopies)});
    const ShapeCase<K::PolygonPrimitive> p = polygon_case();
    cases.push_back({"polygon", "polygon", kPovQuadricCopies, p.eye, p.lo, p.hi, pov_polygon(p.prim),
                     shifts(p, kPovQuadricCopies)});
    const ShapeCase<K::LathePrimitive> la = lathe_case();
    cases.push_back({"lathe", "lathe", kPovQuadricCopies, la.eye, la.lo, la.hi, pov_lathe(la.prim),
                     shifts(la, kPovQuadricCopies)});
    const ShapeCase<K::LathePrimitive> sl = spline_lathe_case();
    cases.push_back({"spline_lathe", "spline_lathe", kPovQuadricCopies, sl.eye, sl.lo, sl.hi, pov_spline_lathe(sl.prim),
                     shifts(sl, kPovQuadricCopies)});
    const ShapeCase<K::LathePrimitive> so = sor_case();
    cases.push_back({"sor", "sor", kPovQuadricCopies, so.eye, so.lo, so.hi, pov_sor(so.prim), shifts(so, kPovQuadricCopies)});
    for (const K::SweepSpline spline : {K::SweepSpline::linear, K::SweepSpline::cubic, K::SweepSpline::b_spline}) {
        const ShapeCase<K::SphereSweepSoA::Row> sw = sweep_case(spline, {});
        const char* name = spline == K::SweepSpline::linear ? "sweep_linear" : spline == K::SweepSpline::cubic ? "sweep_cubic" : "sweep_b_spline";
        cases.push_back({name, name, kPovQuadricCopies, sw.eye, sw.lo, sw.hi, pov_sphere_sweep(spline, sweep_tilt()),
                         shifts(sw, kPovQuadricCopies)});
    }
    const ShapeCase<K::PrismPrimitive> pr = prism_case();
    cases.push_back({"prism", "prism", kPovQuadricCopies, pr.eye, pr.lo, pr.hi, pov_prism(pr.prim),
                     shifts(pr, kPovQuadricCopies)});
    for (const bool conic : {false, true}) {
        const ShapeCase<K::SplinePrismSoA::Row> sp = conic ? conic_prism_case() : spline_prism_case();
        const char* name = conic ? "conic_prism" : "spline_prism";
        cases.push_back({name, name, kPovQuadricCopies, sp.eye, sp.lo, sp.hi, pov_spline_prism(sp.prim),
                         shifts(sp, kPovQuadricCopies)});
    }
    const ShapeCase<K::BlobPrimitive> bl = blob_case();
    cases.push_back({"blob", "blob", kPovQuadricCopies, bl.eye, bl.lo, bl.hi, pov_blob(bl.prim),
                     shifts(bl, kPovQuadricCopies)});
    const ShapeCase<K::BlobPrimitive> bc = blob_cylinder_case();
    cases.push_back({"blob_cylinder", "blob_cylinder", kPovQuadricCopies, bc.eye, bc.lo, bc.hi, pov_blob(bc.prim),
                     shifts(bc, kPovQuadricCopies)});
    const auto poly = [&](const char* shape, const ShapeCase<K::PolySoA::Row>& c) {
        cases.push_back({shape, shape, kPovPolyCopies, c.eye, c.lo, c.hi, pov_poly(c.prim), shifts(c, kPovPolyCopies)});
    };
    poly("poly4", poly4_case());
    poly("poly6", poly6_case());
    poly("poly8", poly8_case());
    const ShapeCase<PatchCase> pa = patch_case();
    cases.push_back({"patch", "patch", kPovQuadricCopies, pa.eye, pa.lo, pa.hi,
                     pov_patch(pa.prim, Affine3::rotate({1, 0.5, 0}, 35)), shifts(pa, kPovQuadricCopies)});
    const ShapeCase<K::CappedPrimitive> cy = cylinder_case(), co = cone_case();
    cases.push_back({"cylinder", "cylinder", kPovQuadricCopies, cy.eye, cy.lo, cy.hi, pov_capped(cy.prim),
                     shifts(cy, kPovQuadricCopies)});
    cases.push_back({"cone", "cone", kPovQuadricCopies, co.eye, co.lo, co.hi, pov_capped(co.prim), shifts(co, kPovQuadricCopies)});
    const ShapeCase<DiscCase> di = disc_case();
    cases.push_back({"disc", "disc", kPovQuadricCopies, di.eye, di.lo, di.hi, pov_disc(di.prim), shifts(di, kPovQuadricCopies)});
    const ShapeCase<K::CsgPrimitive> cs = csg_case();
    cases.push_back({"csg", "csg", kPovQuadricCopies, cs.eye, cs.lo, cs.hi, pov_csg_demo(kCsgDemoPlacement),
                     shifts(cs, kPovQuadricCopies)});
    return cases;
}

void write_pov_scene(const std::filesystem::path& file, const PovCase& c, int copies) {
    const lanecast::bench_shapes::ImageWindow cam = lanecast::bench_shapes::image_window(c.eye, c.lo, c.hi);
    const Vec3<double> w = to_double(cam.w), u = to_double(cam.u), v = to_double(cam.v);
    const double umin = cam.umin, umax = cam.umax, vmin = cam.vmin, vmax = cam.vmax;
    std::ofstream out(file);
    out << "// " << file.filename().string() << " — written by `bench_shapes --write-pov`: bench_shapes' \""
        << c.shape << "\" image set\n"
        << "// (bench_shapes_common.hpp image_window), K = " << copies
        << " copies staggered as bench_shapes' (copy_shift), for bench/povray_side_by_side.sh\n"
        << "// (no light, ambient-only finish). Render: povray +I" << file.filename().string()
        << " -F -D +W512 +H512 -A -MB +WT1\n"
        << "#version 3.7;\n"
        << "global_settings { assumed_gamma 1 }\n"
        << "camera { perspective location " << vec(to_double(cam.eye))
        << "\n  direction " << vec(w + u * ((umin + umax) / 2) + v * ((vmin + vmax) / 2))
        << "\n  right " << vec(u * (umax - umin)) << "\n  up " << vec(v * (vmax - vmin)) << " }\n"
        << "#declare Shape = " << c.object << "\n  texture { pigment { rgb 1 } finish { ambient 1 diffuse 0 } } }\n";
    for (int k = 0; k < copies; ++k) out << "object { Shape translate " << vec(c.shifts[static_cast<std::size_t>(k)]) << " }\n";
    if (!out) throw std::runtime_error("cannot write " + file.string());
}

int write_pov_scenes(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    for (const PovCase& c : pov_cases()) {
        write_pov_scene(dir / (c.shape + "_K1.pov"), c, 1);
        write_pov_scene(dir / (c.shape + "_K" + std::to_string(c.copies) + ".pov"), c, c.copies);
        std::cout << c.shape << ' ' << c.copies << ' ' << c.bench_prefix << '\n';
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (std::string_view(argv[i]) != "--write-pov") continue;
        if (i + 1 >= argc) {
            std::cerr << "usage: bench_shapes --write-pov DIR\n";
            return 2;
        }
        try {
            return write_pov_scenes(argv[i + 1]);
        } catch (const std::exception& e) {
            std::cerr << "bench_shapes --write-pov: " << e.what() << '\n';
            return 1;
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
