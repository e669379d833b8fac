// SPDX-License-Identifier: Apache-2.0
// lanecast/scene.hpp — a scene built in code: materials, lights, camera, objects; commit().
//
// A Scene is built on one thread (add_*, set_*), then committed: commit() validates every
// value as the JSON loader does (the same messages, without line numbers), compiles the
// structure-of-arrays tables and builds the BVH. A committed scene is immutable and may be
// queried (query.hpp) and rendered (render.hpp) from any number of threads at once.
// The JSON scene format (docs/scene-format.md) is the same model: lanecast/scene_json.hpp loads
// a file into a Scene, and a scene built here and the same scene loaded from JSON give
// bit-identical hits and images. The internal layout is private (pimpl), so it may change
// without breaking callers.
#pragma once

#include "lanecast/export.hpp"
#include "lanecast/types.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace lanecast {

// ---- materials, lights, camera, settings (defaults as in docs/scene-format.md) ---------------

// Phong material I = Ia ka C + sum Im [kd C (N.L) + ks S (R.V)^shininess], plus emission and
// Whitted reflection (kr) and refraction (kt, ior). Colours and coefficients >= 0.
struct Material {
    std::string name;                 // unique; used in messages ("materials.NAME")
    Double3 color{1, 1, 1};           // C: diffuse and ambient colour
    Double3 specular_color{1, 1, 1};  // S
    double ka = 0.1, kd = 0.9, ks = 0.0, shininess = 32.0;
    Double3 emission{0, 0, 0};        // light the surface emits (seen lit by itself)
    double reflectivity = 0.0;        // 0..1
    double transparency = 0.0;        // 0..1: light passed untinted (POV-Ray's transmit)
    double filter = 0.0;              // 0..1: light passed tinted by color (POV-Ray's filter);
                                      // transparency + filter <= 1
    double ior = 1.0;                 // > 0: index of refraction (inside / outside)
    Double3 absorption{0, 0, 0};      // >= 0 per unit length: Beer-Lambert exp(-absorption d)
                                      // over the distance d travelled inside the solid
};

// Pinhole camera: eye != target, up not parallel to target - eye, 0 < fov_y_degrees < 180.
struct Camera {
    Double3 eye{0, 0, -5};
    Double3 target{0, 0, 0};
    Double3 up{0, 1, 0};
    double fov_y_degrees = 45.0;
};

// 1 / (constant + linear d + quadratic d^2); all >= 0, not all 0.
struct Attenuation {
    double constant = 1, linear = 0, quadratic = 0;
};

// Every light: colour and intensity (>= 0, colour * intensity at most 1e20) and whether it
// casts shadows.
struct LightBase {
    Double3 color{1, 1, 1};
    double intensity = 1.0;
    bool shadows = true;
};
struct PointLight : LightBase {
    Double3 position{0, 0, 0};
    Attenuation attenuation;
};
struct DirectionalLight : LightBase {
    Double3 direction{0, 0, 1};  // the way the light travels; non-zero
};
// A cone: 0 < cone_angle_degrees <= 90 (half-angle), 0 <= soft_edge_degrees <= cone_angle,
// falloff >= 0 (cos^falloff inside the cone).
struct Cone {
    double cone_angle_degrees = 90, falloff = 0, soft_edge_degrees = 0;
};
struct SpotLight : LightBase {
    Double3 position{0, 0, 0};
    Double3 direction{0, 0, 1};  // non-zero
    Cone cone;
    Attenuation attenuation;
};
// A spot at the camera's eye pointing along the view; it follows the camera at render time.
struct Headlight : LightBase {
    Cone cone;
    Attenuation attenuation;
};
// How an area light is simulated: `samples` points (soft shadows), or one point light at its
// centre (hard shadows, the same total intensity).
enum class AreaSampling { area, center };
// Which direction an area light's highlights come from: each sample's (every sample lights the
// highlight) or the centre's (POV-Ray's default: one highlight, dimmed by the samples' shadows).
enum class AreaHighlights { samples, centre };
struct AreaLightBase : LightBase {
    Double3 position{0, 0, 0};   // the centre
    int samples = 16;            // 1..4096
    AreaSampling sampling = AreaSampling::area;
    bool visible = false;        // rays see the glowing emitter
    Attenuation attenuation;
    // An area spotlight (POV-Ray's spotlight with area_light): with spot, every sample point
    // shines only inside the cone around the light's axis (a disc's normal; a rect's
    // spot_direction, or cross(edge_u, edge_v) when that is zero).
    bool spot = false;
    Cone cone;
    AreaHighlights highlights = AreaHighlights::samples;
    // Adaptive sampling: every fourth sample first, the others only where those disagree (the
    // penumbra); outside it the light is their mean. Deterministic, like every sample.
    bool adaptive = false;
};
struct RectLight : AreaLightBase {
    Double3 edge_u{1, 0, 0}, edge_v{0, 0, 1};  // full edge vectors: non-zero, not parallel
    Double3 spot_direction{0, 0, 0};           // the cone's axis; zero: cross(edge_u, edge_v)
};
struct DiscLight : AreaLightBase {
    Double3 normal{0, -1, 0};  // non-zero
    double radius = 1.0;       // > 0
};

// Image size and the render settings of the scene format's "image" and "render" objects.
struct RenderSettings {
    int width = 640, height = 480;   // 1..16384
    Double3 background{0, 0, 0};
    Double3 ambient{0, 0, 0};        // Ia
    double shadow_offset = 1.0e-5;   // >= 0, relative to the coordinates' magnitude
    std::string accuracy = "default";  // "fast|default|robust[,knob=value...]" (docs/accuracy)
    int max_depth = 5;               // 0..16 reflection/refraction bounces
    double min_weight = 1.0 / 255;   // 0..1: secondary rays whose weight is below it are not traced
    int samples_per_pixel = 1;       // 1..256
    double adaptive_threshold = -1;  // >= 0: supersample only where neighbours differ; < 0 off
    std::vector<std::string> disable_effects;  // effect names (docs/scene-format.md)
};

// ---- shapes (object space; ObjectOptions::transform places them) -----------------------------

struct Sphere {
    Double3 center{0, 0, 0};
    double radius = 1.0;  // > 0
};
struct Plane {
    Double3 point{0, 0, 0};
    Double3 normal{0, 1, 0};  // non-zero; the half-space behind it is "inside" (CSG)
};
struct Triangle {
    Double3 a, b, c;
};
enum class QuadricType { ellipsoid, cylinder, cone, paraboloid, hyperbolic_paraboloid, hyperboloid, hyperboloid2, raw };
// A named quadric with semi-axes `radii` (all > 0), or shape raw with the 10 coefficients of
// xx, yy, zz, xy, xz, yz, x, y, z, 1 (not all 0); optionally clipped to an object-space box.
struct Quadric {
    QuadricType shape = QuadricType::ellipsoid;
    Double3 radii{1, 1, 1};
    double coefficients[10] = {};
    bool clipped = false;
    Double3 clip_min{0, 0, 0}, clip_max{0, 0, 0};  // min < max on every axis
};
// About the object's y axis: 0 < minor < major.
struct Torus {
    double major = 1.0, minor = 0.25;
};
// Closed loops of coplanar points (each at least 3), even-odd filled; the first sets the front.
struct Polygon {
    std::vector<std::vector<Double3>> loops;
};
// How a prism's profile loops are read (POV-Ray's prism splines; docs/scene-format.md, prisms):
// linear, the vertices (at least 3); quadratic, a guide point then on-curve points whose last
// repeats the first; cubic (Catmull-Rom), a control point, on-curve points whose last repeats
// the first, a control point; bezier, groups of 4 (start, two controls, end) joined end to start.
enum class PrismSpline { linear, quadratic, cubic, bezier };
// linear: extruded along y over [y_lo, y_hi]; conic: the profile scaled by y toward the origin
// (0 <= y_lo; no bottom cap when y_lo = 0).
enum class PrismSweep { linear, conic };
// Profile loops of (x, z) points in the object's xz plane, even-odd filled, swept over
// [y_lo, y_hi].
struct Prism {
    std::vector<std::vector<std::pair<double, double>>> loops;
    double y_lo = 0, y_hi = 1;
    PrismSpline spline = PrismSpline::linear;
    PrismSweep sweep = PrismSweep::linear;
    bool open = false;  // walls only (POV-Ray's open): a tube, not a solid
};
// How a lathe's profile is read (POV-Ray's lathe splines; docs/scene-format.md, lathes):
// linear, a polyline (at least 2 points); quadratic, a guide point then on-curve points (at
// least 3 in all); cubic (Catmull-Rom), a control point, on-curve points, a control point (at
// least 4); bezier, groups of 4 (start, two controls, end).
enum class LatheSpline { linear, quadratic, cubic, bezier };
// A profile of (r, y) points (r >= 0) read as `spline` says, turned about the y axis.
struct Lathe {
    std::vector<std::pair<double, double>> profile;
    LatheSpline spline = LatheSpline::linear;
};
// POV-Ray's sor: (r, y) points (r >= 0, at least 4, y strictly increasing) turned about the y
// axis, r^2 a cubic in y between the second point and the last but one (the first and last set
// the end slopes); closed by discs at both ends unless `open`.
struct Sor {
    std::vector<std::pair<double, double>> points;
    bool open = false;
};
// How a sphere sweep's path runs through its spheres (POV-Ray's sphere_sweep): linear (at
// least 2 spheres), cubic (Catmull-Rom, at least 4; from the second sphere to the last but one)
// or b_spline (uniform cubic B-spline, at least 4; near the spheres, not through them).
enum class SphereSweepSpline { linear, cubic, b_spline };
// The union of the spheres along the path, the radius interpolated as the centre is.
struct SphereSweep {
    struct Control {
        Double3 center;
        double radius = 1;  // > 0
    };
    std::vector<Control> spheres;
    SphereSweepSpline spline = SphereSweepSpline::linear;
};
struct Box {
    Double3 min{-1, -1, -1}, max{1, 1, 1};  // min < max
};
// A flat disc of `radius` about `center`, facing `normal` (non-zero), with an optional hole:
// 0 <= hole_radius < radius. Two-sided, like a plane.
struct Disc {
    Double3 center{0, 0, 0};
    Double3 normal{0, 1, 0};
    double radius = 1.0;
    double hole_radius = 0.0;
};
// POV-Ray's capped cylinder from `base` to `cap` (apart) of radius > 0, a closed solid; `open`
// leaves its end caps off (a tube: then not a solid, and not a CSG child).
struct Cylinder {
    Double3 base{0, 0, 0}, cap{0, 1, 0};
    double radius = 1.0;
    bool open = false;
};
// POV-Ray's cone (CappedCone: Cone is a spot light's): the frustum from `base` (base_radius) to
// `cap` (cap_radius), radii >= 0 and not both 0 (0 at one end: a pointed cone), a closed solid;
// `open` as for Cylinder.
struct CappedCone {
    Double3 base{0, 0, 0};
    double base_radius = 1.0;
    Double3 cap{0, 1, 0};
    double cap_radius = 0.0;
    bool open = false;
};
// A polynomial implicit surface f(x, y, z) = sum c_ijk x^i y^j z^k = 0 (POV-Ray's poly), inside
// where f < 0, clipped to the box [clip_min, clip_max] (min < max) when `clipped`, unbounded
// otherwise (hits farther than 1e6 object units are not reported). 2 <= degree <= 8;
// `coefficients` lists every term of total degree <= degree in POV-Ray's order (x's exponent
// descending, then y's, then z's; for degree 2: x^2 xy xz x y^2 yz y z^2 z 1),
// (degree + 1)(degree + 2)(degree + 3) / 6 of them, not all zero, each within +-1e30.
struct Poly {
    int degree = 2;
    std::vector<double> coefficients;
    Double3 clip_min{-1, -1, -1}, clip_max{1, 1, 1};
    bool clipped = true;
};
// A blob: the surface where the summed field of its components reaches threshold > 0. The field
// is POV-Ray's polynomial soft objects, s (1 - q)^2 with q = distance^2 / radius^2 (0 beyond the
// radius), or Blinn's exponential one, s e^-q lowered by 1e-4 threshold and cut at 0 (|s| must
// exceed 1e-4 threshold). 1 to 2^20 components: spheres (`center`) or, when `cylinder`, cylinders
// with hemispherical ends from `center` to `end` (the distance is to the segment).
enum class BlobField { polynomial, exponential };
struct Blob {
    struct Component {
        Double3 center{0, 0, 0};
        double radius = 1.0;    // > 0
        double strength = 1.0;  // != 0; at least one > 0
        bool cylinder = false;
        Double3 end{0, 0, 0};  // a cylinder's other end, apart from center
    };
    double threshold = 0.5;
    std::vector<Component> components;
    BlobField field = BlobField::polynomial;
};
// Constructive solid geometry over spheres, quadrics without a clip box, planes (half-spaces),
// boxes, tori, closed cylinders and cones, and CSG solids; each child has its own transform, applied before the parent's.
// union and intersection: >= 1 child; difference: >= 2 (the first minus the others).
enum class CsgOp { union_, intersection, difference };
struct CsgChild;
struct Csg {
    CsgOp op = CsgOp::union_;
    std::vector<CsgChild> children;
};
struct LANECAST_API CsgChild {
    enum class Kind { sphere, quadric, plane, box, torus, csg, cylinder, cone } kind = Kind::sphere;
    Sphere sphere;
    Quadric quadric;
    Plane plane;
    Box box;
    Torus torus;
    std::shared_ptr<Csg> csg;  // Kind::csg
    std::optional<Transform> transform;
    Cylinder cylinder;  // closed (open = false)
    CappedCone cone;    // closed (open = false)
    // The material this child's surfaces show (and its own children's that set none); empty:
    // its parent's, up to the object's ObjectOptions::material.
    std::optional<MaterialId> material;
    // The complement of this child's solid (POV-Ray's inverse): everything outside it. An
    // intersection with an inverse child subtracts it; the object as a whole must stay bounded.
    bool inverse = false;

    static CsgChild of(const Sphere& s, std::optional<Transform> t = {});
    static CsgChild of(const Quadric& q, std::optional<Transform> t = {});
    static CsgChild of(const Plane& p, std::optional<Transform> t = {});
    static CsgChild of(const Box& b, std::optional<Transform> t = {});
    static CsgChild of(const Torus& t, std::optional<Transform> tr = {});
    static CsgChild of(Csg c, std::optional<Transform> t = {});
    static CsgChild of(const Cylinder& c, std::optional<Transform> t = {});
    static CsgChild of(const CappedCone& c, std::optional<Transform> t = {});
};
// How a height field is traced: walked on its own grid (16-bit samples and a min-max hierarchy,
// up to 32768 heights a side, memory about 3.3 bytes per height), or tessellated into two
// triangles per cell (up to 2048 a side, heights kept in full precision).
enum class HeightFieldMethod { grid, mesh };
// POV-Ray's height_field: heights[j * width + i] in [0, 1] at x = i / (width - 1),
// z = j / (depth - 1), so the field fills the unit box; width, depth >= 2; each cell is two
// triangles (split from (i, j) to (i + 1, j + 1)), and cells wholly below water_level are left
// out. Heights outside [0, 1] are allowed; the grid then spreads its 16 bits over their range.
struct HeightField {
    const float* heights = nullptr;  // borrowed: read by add(), not kept
    int width = 0, depth = 0;
    double water_level = 0;
    bool smooth = false;  // interpolated vertex normals
    HeightFieldMethod method = HeightFieldMethod::grid;
};
// How a bicubic patch is traced: intersected directly (Newton on the ray's two planes, with
// exact silhouettes and normals), or tessellated into triangles.
enum class PatchMethod { direct, tessellated };
// A bicubic Bezier patch, points[4 * j + i] = P[i][j]. Tessellated: on a grid of `subdivisions`
// cells (each 1..1024), or, when subdivisions are 0, to `tolerance` (0: 1e-3 of the points'
// bounding-box diagonal), with the error bound of Filip et al. 1986, and shaded with
// interpolated normals when `smooth`; subdivisions, tolerance and smooth = false apply to
// PatchMethod::tessellated only.
struct BicubicPatch {
    Double3 points[16];
    PatchMethod method = PatchMethod::direct;
    int subdivisions_u = 0, subdivisions_v = 0;
    double tolerance = 0;
    bool smooth = true;
};

// ---- caller arrays ----------------------------------------------------------------------------

// `count` xyz triples of float; consecutive triples `stride` bytes apart (12: packed).
struct Float3View {
    const float* data = nullptr;
    std::size_t count = 0;
    std::size_t stride = 3 * sizeof(float);
};
// `count` floats, `stride` bytes apart.
struct FloatView {
    const float* data = nullptr;
    std::size_t count = 0;
    std::size_t stride = sizeof(float);
};

// Spheres from caller arrays: centers[i], radii[i] (or one `radius` for all when radii.data is
// null). One object; hits name sphere i as its primitive i. add_spheres reads the arrays before
// it returns (one copy); the caller may free them at once.
struct SpheresView {
    Float3View centers;
    FloatView radii;
    float radius = 1.0f;
};

// An indexed triangle mesh from the caller's vertex and index buffers: triangle k has vertices
// indices[k * index_stride / 4 + 0..2]; every index < vertices.count. normals: empty (flat) or
// one unit shading normal per vertex. Hits name triangle k as primitive k.
struct MeshView {
    Float3View vertices;
    const std::uint32_t* indices = nullptr;
    std::size_t triangle_count = 0;
    std::size_t index_stride = 3 * sizeof(std::uint32_t);  // bytes between triangles
    Float3View normals;
};

// Who owns a caller buffer handed to add():
//  copy   - add() copies it (once, into compact float arrays); the caller may free it at once.
//  shared - no copy: the caller promises the buffer lives, unchanged, until commit() returns
//           (commit reads it straight into the renderer's tables), as Embree's shared buffers.
enum class Sharing { copy, shared };

// Options every object takes.
struct ObjectOptions {
    // An id from add_material. A scene committed without any material gets one, Material{},
    // as id 0.
    MaterialId material = 0;
    std::optional<Transform> transform;    // object -> world; invertible
    bool no_shadow = false;                // shadow rays pass through it (POV-Ray's no_shadow)
};

// What a committed scene holds (the CLI's `lanecast info` prints it).
struct SceneInfo {
    int width = 0, height = 0;
    struct Primitives {
        std::string kind;   // the internal primitive kind ("sphere", "triangle", ...)
        std::size_t count;
        bool bounded;       // false for kinds outside the BVH (planes)
    };
    std::vector<Primitives> primitives;  // every kind, in the renderer's order
    std::vector<std::pair<std::string, int>> lights;              // per light kind with at least one
    // Every light as the renderer simulates it, in its light table's order (the order added;
    // an area light simulated as its centre, or with area lights disabled, is a "point").
    struct Light {
        std::string kind;    // "point", "directional", "spot", "headlight", "rect" or "disc"
        Double3 position;    // where it is (a headlight: the camera's eye; area lights: the
                             // centre); float values, as the renderer holds them
        Double3 direction;   // the way it shines (directional, spot, headlight), float values
        bool shadows = true;
    };
    std::vector<Light> light_table;
    int shadowing_lights = 0;
    std::size_t materials = 0, objects = 0;
    // object_primitives[id]: how many primitive numbers hits on object `id` can report
    // (Hit::primitive is below it; 0 for an object that compiled to nothing, such as a height
    // field wholly under water). Its prefix sums number every primitive of the scene in object
    // order, as one Embree geometry holding all of them would.
    std::vector<std::uint32_t> object_primitives;
    std::vector<std::string> effects;  // the effects the renderer simulates for this scene
    bool bounded = false;              // bounds_min/max are meaningful
    Double3 bounds_min, bounds_max;    // of the bounded primitives
    // The BVH (present when the scene has bounded primitives).
    bool bvh = false;
    std::uint64_t bvh_nodes = 0, bvh_leaves = 0, bvh_primitives = 0, bvh_bytes = 0;
    double build_seconds = 0;
};

// How commit() builds: serially on the caller's thread (threads = 1, the default: no thread
// is started), or in parallel on `threads` threads (0: all hardware threads), which starts
// oneTBB workers. lanecast/tbb.hpp takes a tbb::task_arena instead.
struct CommitOptions {
    static constexpr int kCallerArena = -1;  // the oneTBB arena the calling thread is in
    int threads = 1;
};

struct SceneData;  // private

// A scene. Movable, not copyable. Building (add_*, set_*, commit) is not thread-safe; a
// committed scene is immutable and every const member and every query/render call on it is
// safe from any number of threads at once. Every add_* and set_* throws Error (Kind::usage)
// on a committed scene; values are validated by commit(), not by add_*.
class LANECAST_API Scene {
public:
    explicit Scene(std::string name = "scene");
    ~Scene();
    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    Scene(const Scene&) = delete;
    Scene& operator=(const Scene&) = delete;

    const std::string& name() const noexcept;

    MaterialId add_material(const Material& m);
    void set_camera(const Camera& c);
    Camera camera() const;
    void set_render_settings(const RenderSettings& r);
    RenderSettings render_settings() const;

    // Lights, numbered in the order added.
    std::uint32_t add_light(const PointLight& l);
    std::uint32_t add_light(const DirectionalLight& l);
    std::uint32_t add_light(const SpotLight& l);
    std::uint32_t add_light(const Headlight& l);
    std::uint32_t add_light(const RectLight& l);
    std::uint32_t add_light(const DiscLight& l);

    // Objects, numbered in the order added. Each shape is copied.
    ObjectId add(const Sphere& s, const ObjectOptions& o = {});
    ObjectId add(const Plane& p, const ObjectOptions& o = {});
    ObjectId add(const Triangle& t, const ObjectOptions& o = {});
    ObjectId add(const Quadric& q, const ObjectOptions& o = {});
    ObjectId add(const Torus& t, const ObjectOptions& o = {});
    ObjectId add(const Polygon& p, const ObjectOptions& o = {});
    ObjectId add(const Prism& p, const ObjectOptions& o = {});
    ObjectId add(const Lathe& l, const ObjectOptions& o = {});
    ObjectId add(const Sor& s, const ObjectOptions& o = {});
    ObjectId add(const SphereSweep& s, const ObjectOptions& o = {});
    ObjectId add(const Box& b, const ObjectOptions& o = {});
    ObjectId add(const Blob& b, const ObjectOptions& o = {});
    ObjectId add(const Csg& c, const ObjectOptions& o = {});
    ObjectId add(const HeightField& h, const ObjectOptions& o = {});
    ObjectId add(const BicubicPatch& p, const ObjectOptions& o = {});
    ObjectId add(const Disc& d, const ObjectOptions& o = {});
    ObjectId add(const Poly& p, const ObjectOptions& o = {});
    ObjectId add(const Cylinder& c, const ObjectOptions& o = {});
    ObjectId add(const CappedCone& c, const ObjectOptions& o = {});
    // Caller arrays (see Sharing for who owns them).
    ObjectId add_spheres(const SpheresView& spheres, const ObjectOptions& o = {});
    ObjectId add_mesh(const MeshView& mesh, const ObjectOptions& o = {}, Sharing sharing = Sharing::copy);

    // Validates, compiles and builds the BVH. Throws Error (Kind::invalid with the value's path,
    // as "objects[2].radius") and leaves the scene uncommitted; OutOfMemory (a std::bad_alloc)
    // naming the step when memory runs out. Committing twice is a no-op.
    void commit(const CommitOptions& options = {});
    bool committed() const noexcept;

    std::size_t object_count() const noexcept;
    SceneInfo info() const;  // requires committed()

    // Internal: the library's own components reach the compiled data through this.
    SceneData& data() noexcept { return *data_; }
    const SceneData& data() const noexcept { return *data_; }

private:
    std::unique_ptr<SceneData> data_;
};

// The library version, "MAJOR.MINOR.PATCH" (lanecast/version.hpp has it at compile time).
LANECAST_API const char* version() noexcept;

}  // namespace lanecast
