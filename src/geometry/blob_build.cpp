// SPDX-License-Identifier: Apache-2.0
// src/geometry/blob_build.cpp — a blob's construction at scene compile time (double): checks
// (make_blob), the cutting into cells (split_blob) and the table of cells (blob_table), as
// src/geometry/blob.hpp describes them. Out of line: the kernels' header stays free of it.
#include "src/geometry/blob.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lanecast {

double blob_support_radius(const BlobComponent& c, BlobFieldKind field, double threshold) noexcept {
    if (field == BlobFieldKind::polynomial) return c.radius;
    return c.radius * std::sqrt(std::log(std::abs(c.strength) / (kBlobCutoff * threshold)));
}

namespace {

struct BlobBox {
    Vec3<double> lo, hi;
};
BlobBox blob_support_box(const BlobComponent& c, double support) noexcept {
    const Vec3<double> e = c.cylinder ? c.end : c.center;
    return {{std::min(c.center.x, e.x) - support, std::min(c.center.y, e.y) - support, std::min(c.center.z, e.z) - support},
            {std::max(c.center.x, e.x) + support, std::max(c.center.y, e.y) + support, std::max(c.center.z, e.z) + support}};
}
bool blob_boxes_overlap(const BlobBox& a, const BlobBox& b) noexcept {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
           b.lo.z <= a.hi.z;
}

}  // namespace

BlobPrimitive make_blob(double threshold, const std::vector<BlobComponent>& components, const Affine3& object_to_world,
                        BlobFieldKind field) {
    if (!object_to_world.invertible()) throw std::invalid_argument("transform is singular or not finite");
    if (!(threshold > 0) || !std::isfinite(threshold)) throw std::invalid_argument("blob threshold must be > 0");
    if (components.empty() || components.size() > kMaxBlobComponents)
        throw std::invalid_argument("a blob needs 1 to " + std::to_string(kMaxBlobComponents) + " components, got " +
                                    std::to_string(components.size()));
    BlobPrimitive b;
    b.center = object_to_world.translation();
    b.to_object = inverse_linear_part(object_to_world);
    b.to_world = object_to_world;
    b.threshold = threshold;
    b.field = field;
    b.components = components;
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3<double> lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (const BlobComponent& c : components) {
        if (!(c.radius > 0) || !std::isfinite(c.radius) || !(c.strength != 0) || !std::isfinite(c.strength) ||
            !std::isfinite(c.center.x + c.center.y + c.center.z) || !std::isfinite(c.end.x + c.end.y + c.end.z))
            throw std::invalid_argument("blob components need a finite centre, radius > 0 and strength != 0");
        // radius^2 is stored in float, and the kernel divides by it.
        if (!(c.radius * c.radius >= 1e-30 && c.radius * c.radius <= 1e30))
            throw std::invalid_argument("a blob component's radius must lie between 1e-15 and 1e15");
        if (c.cylinder && !(length(c.end - c.center) > 1e-6 * c.radius))
            throw std::invalid_argument("a blob cylinder's ends must lie apart (a sphere has a centre only)");
        if (field == BlobFieldKind::exponential && !(std::abs(c.strength) > kBlobCutoff * threshold))
            throw std::invalid_argument(
                "an exponential blob component's |strength| must exceed 1e-4 x threshold (below it, it has no support)");
        if (c.strength < 0) continue;  // the surface lies inside the positive components' supports
        const BlobBox box = blob_support_box(c, blob_support_radius(c, field, threshold));
        lo = {std::min(lo.x, box.lo.x), std::min(lo.y, box.lo.y), std::min(lo.z, box.lo.z)};
        hi = {std::max(hi.x, box.hi.x), std::max(hi.y, box.hi.y), std::max(hi.z, box.hi.z)};
    }
    if (!(lo.x <= hi.x)) throw std::invalid_argument("a blob needs at least one component with strength > 0");
    b.box_lo = lo, b.box_hi = hi;
    b.bounds = placed_box_bounds(object_to_world, lo, hi);
    return b;
}

std::vector<BlobPrimitive> split_blob(const BlobPrimitive& blob) {
    // Support boxes padded by 1e-6 of the blob's size and magnitude, more than the float rounding
    // of a cell's box (blob_table rounds it outward): a component that reaches the rounded box
    // is listed.
    const Vec3<double> extent = blob.box_hi - blob.box_lo;
    const double pad = 1e-6 * std::max({length(extent), std::abs(blob.box_lo.x), std::abs(blob.box_lo.y),
                                        std::abs(blob.box_lo.z), std::abs(blob.box_hi.x), std::abs(blob.box_hi.y),
                                        std::abs(blob.box_hi.z)});
    std::vector<BlobBox> boxes;
    std::vector<double> supports;
    boxes.reserve(blob.components.size());
    supports.reserve(blob.components.size());
    for (const BlobComponent& c : blob.components) {
        supports.push_back(blob_support_radius(c, blob.field, blob.threshold));
        boxes.push_back(blob_support_box(c, supports.back() + pad));
    }
    std::vector<BlobPrimitive> cells;
    // The cell box from the boxes of the listed components: the positive ones' hull within `box`.
    const auto shrink = [&](const BlobBox& box, const std::vector<std::uint32_t>& list, BlobBox& out) {
        constexpr double inf = std::numeric_limits<double>::infinity();
        out = {{inf, inf, inf}, {-inf, -inf, -inf}};
        for (std::uint32_t k : list) {
            if (blob.components[k].strength < 0) continue;
            const BlobBox& b = boxes[k];
            out.lo = {std::min(out.lo.x, b.lo.x), std::min(out.lo.y, b.lo.y), std::min(out.lo.z, b.lo.z)};
            out.hi = {std::max(out.hi.x, b.hi.x), std::max(out.hi.y, b.hi.y), std::max(out.hi.z, b.hi.z)};
        }
        out.lo = {std::max(out.lo.x, box.lo.x), std::max(out.lo.y, box.lo.y), std::max(out.lo.z, box.lo.z)};
        out.hi = {std::min(out.hi.x, box.hi.x), std::min(out.hi.y, box.hi.y), std::min(out.hi.z, box.hi.z)};
        return out.lo.x <= out.hi.x && out.lo.y <= out.hi.y && out.lo.z <= out.hi.z;
    };
    const auto overlapping = [&](const BlobBox& box, const std::vector<std::uint32_t>& from) {
        std::vector<std::uint32_t> out;
        for (std::uint32_t k : from)
            if (blob_boxes_overlap(boxes[k], box)) out.push_back(k);
        return out;
    };
    BlobPrimitive shell = blob;  // the blob's fields without its components (a cell lists its own)
    shell.components = {};
    const auto emit = [&](const BlobBox& box, const std::vector<std::uint32_t>& list) {
        BlobPrimitive cell = shell;
        cell.components.reserve(list.size());
        for (std::uint32_t k : list) cell.components.push_back(blob.components[k]);
        cell.box_lo = box.lo, cell.box_hi = box.hi;
        cell.bounds = placed_box_bounds(blob.to_world, box.lo, box.hi);
        cells.push_back(std::move(cell));
    };
    struct Work {
        BlobBox box;
        std::vector<std::uint32_t> list;
        int depth;
    };
    std::vector<std::uint32_t> all(blob.components.size());
    for (std::uint32_t k = 0; k < all.size(); ++k) all[k] = k;
    std::vector<Work> stack;
    stack.push_back({{blob.box_lo, blob.box_hi}, std::move(all), 0});
    while (!stack.empty()) {
        Work w = std::move(stack.back());
        stack.pop_back();
        BlobBox shrunk;
        if (!shrink(w.box, w.list, shrunk)) continue;  // no positive component: no surface
        std::vector<std::uint32_t> list = overlapping(shrunk, w.list);
        double support_sum = 0;
        for (std::uint32_t k : list) support_sum += supports[k];
        const Vec3<double> size = shrunk.hi - shrunk.lo;
        const double sides[3] = {size.x, size.y, size.z};
        const double lows[3] = {shrunk.lo.x, shrunk.lo.y, shrunk.lo.z}, highs[3] = {shrunk.hi.x, shrunk.hi.y, shrunk.hi.z};
        const double mean_support = support_sum / double(list.size());
        if (list.size() > kBlobCellTarget && w.depth < kBlobCellDepth) {
            // The halving (of a side wider than twice the mean support: halving a narrower one
            // only copies the supports into both halves) that leaves the fewest listed in all.
            int best_axis = -1;
            std::vector<std::uint32_t> best_l, best_r;
            BlobBox best_left, best_right;
            for (int axis = 0; axis < 3; ++axis) {
                if (!(sides[axis] > 2 * mean_support)) continue;
                const double mid = 0.5 * (lows[axis] + highs[axis]);
                BlobBox left = shrunk, right = shrunk;
                (axis == 0 ? left.hi.x : axis == 1 ? left.hi.y : left.hi.z) = mid;
                (axis == 0 ? right.lo.x : axis == 1 ? right.lo.y : right.lo.z) = mid;
                std::vector<std::uint32_t> l = overlapping(left, list), r = overlapping(right, list);
                if (l.size() == list.size() && r.size() == list.size()) continue;  // halving does not help
                if (best_axis < 0 || l.size() + r.size() < best_l.size() + best_r.size()) {
                    best_axis = axis, best_left = left, best_right = right;
                    best_l = std::move(l), best_r = std::move(r);
                }
            }
            if (best_axis >= 0) {
                stack.push_back({best_right, std::move(best_r), w.depth + 1});
                stack.push_back({best_left, std::move(best_l), w.depth + 1});
                continue;
            }
        }
        emit(shrunk, list);
    }
    return cells;
}

BlobSoA blob_table(const std::vector<BlobPrimitive>& cells, const std::vector<std::int32_t>& materials) {
    BlobSoA s;
    s.resize(cells.size());
    std::size_t total = 0;
    for (const BlobPrimitive& b : cells) total += b.components.size();
    s.resize_components(total);
    std::size_t next = 0;
    const auto down = [](double x) { return std::nextafter(static_cast<float>(x), -std::numeric_limits<float>::infinity()); };
    const auto up = [](double x) { return std::nextafter(static_cast<float>(x), std::numeric_limits<float>::infinity()); };
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const BlobPrimitive& b = cells[i];
        store_object_frame(s, i, b.center, b.to_object);
        s.threshold[i] = static_cast<float>(b.threshold);
        s.field[i] = static_cast<std::int32_t>(b.field);
        double magnitude = b.threshold;
        for (const BlobComponent& c : b.components) magnitude += std::abs(c.strength);
        s.slack[i] = static_cast<float>(magnitude * double(kBlobRoundingSlack));
        // Outward to float (a cell's rounded box still holds the surface inside it).
        s.cell_lo_x[i] = down(b.box_lo.x), s.cell_lo_y[i] = down(b.box_lo.y), s.cell_lo_z[i] = down(b.box_lo.z);
        s.cell_hi_x[i] = up(b.box_hi.x), s.cell_hi_y[i] = up(b.box_hi.y), s.cell_hi_z[i] = up(b.box_hi.z);
        set_stored_bounds(s, i, b.bounds);
        s.comp_begin[i] = static_cast<std::int32_t>(next);
        s.comp_count[i] = static_cast<std::int32_t>(b.components.size());
        s.material[i] = materials[i];
        s.max_components = std::max(s.max_components, s.comp_count[i]);
        for (const BlobComponent& c : b.components) {
            const Vec3<double> axis = c.cylinder ? c.end - c.center : Vec3<double>{0, 0, 0};
            s.comp_x[next] = static_cast<float>(c.center.x);
            s.comp_y[next] = static_cast<float>(c.center.y);
            s.comp_z[next] = static_cast<float>(c.center.z);
            s.comp_ax[next] = static_cast<float>(axis.x);
            s.comp_ay[next] = static_cast<float>(axis.y);
            s.comp_az[next] = static_cast<float>(axis.z);
            s.comp_inv_len2[next] = c.cylinder ? static_cast<float>(1.0 / dot(axis, axis)) : 0.0f;
            s.comp_inv_r2[next] = static_cast<float>(1.0 / (c.radius * c.radius));
            s.comp_strength[next] = static_cast<float>(c.strength);
            const double floor = kBlobCutoff * b.threshold / std::abs(c.strength);
            s.comp_floor[next] = b.field == BlobFieldKind::exponential ? static_cast<float>(floor) : 0.0f;
            // Beyond reach the kernel's field is 0: e^-q <= floor (with exp_nonpositive's error
            // and float's rounding of floor covered by 1e-4 relative), or q >= 1.
            s.comp_reach[next] = b.field == BlobFieldKind::exponential
                                     ? up(-std::log(double(s.comp_floor[next]) * (1 - 1e-4)))
                                     : 1.0f;
            ++next;
        }
    }
    return s;
}

}  // namespace lanecast
