// SPDX-License-Identifier: Apache-2.0
// src/shapes/csg.cpp — CsgBinding's checks (validate()) and compile step (compile()).
//
// The checks follow the parser (csg_format.cpp) check by check, with its messages, so a
// Description built in code fails where and as a file would.
#include "src/shapes/csg.hpp"

#include "src/geometry/csg.hpp"
#include "src/scene/checker.hpp"
#include "src/shapes/row_sink.hpp"
#include "src/shapes/shape_list.hpp"
#include "src/scene/suggest.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace lanecast::scene {

void CsgBinding::check(const Checker& c, const std::string& p, const CsgDesc& g) {
    const char* op = g.op == CsgOp::union_ ? "union" : g.op == CsgOp::intersection ? "intersection"
                                                  : g.op == CsgOp::difference  ? "difference"
                                                                               : nullptr;
    if (op == nullptr) c.fail(key_path(p, "operation"), "unknown csg operation " + std::to_string(static_cast<int>(g.op)));
    const std::string at = key_path(p, "children");
    const std::size_t least = g.op == CsgOp::difference ? 2 : 1;
    if (g.children.size() < least)
        c.fail(at, "a csg " + std::string(op) + " needs at least " + std::to_string(least) + " children, got " +
                       std::to_string(g.children.size()));
    // The child types the parser admits, and the keys a quadric child accepts (no clip box).
    const auto& kChildTypes = kCsgChildTypes;
    for (std::size_t k = 0; k < g.children.size(); ++k) {
        const ObjectDesc& child = g.children[k];
        const std::string cp = index_path(at, k);
        const std::string type = shape_format_name(child.shape);
        if (std::find(std::begin(kChildTypes), std::end(kChildTypes), type) == std::end(kChildTypes)) {
            std::string known;
            for (std::string_view n : kChildTypes) known += (known.empty() ? "'" : ", '") + std::string(n) + "'";
            c.fail(key_path(cp, "type"), "unknown csg child type '" + type + "'" + suggestion(type, kChildTypes) +
                                             " (known: " + known + ")");
        }
        if (const auto* q = std::get_if<QuadricDesc>(&child.shape); q != nullptr && q->clipped)
            c.fail(key_path(cp, "clip"),
                   "unknown key 'clip' (accepted: 'type', 'material', 'shape', 'radii', 'coefficients', 'transform', 'inverse')");
        if (child.has_material) {
            const std::size_t materials = c.description().materials.size();
            if (child.material < 0 || static_cast<std::size_t>(child.material) >= materials)
                c.fail(key_path(cp, "material"), "material index " + std::to_string(child.material) +
                                                     " is out of range: the scene has " + std::to_string(materials) + " materials");
        }
        check_shape(c, cp, child.shape);
        check_transform(c, cp, child.transform);
    }
}

CsgNode csg_expression(const Description& d, const ObjectDesc& o, const Affine3& parent, std::int32_t inherited) {
    const std::int32_t material = o.has_material ? o.material : inherited;
    const Affine3 m = then(o.transform, parent);
    // The loader bounds each object's own transform; the composition with the parents' is only
    // known here, and must stay in float range both ways (the kernels run in float).
    const auto in_float_range = [](const Affine3& a) {
        for (const auto& row : a.m)
            for (double v : row)
                if (!(std::abs(v) <= double(std::numeric_limits<float>::max()))) return false;
        return true;
    };
    if (!m.invertible() || !in_float_range(m) || !in_float_range(m.inverse()))
        throw SceneError(d.name, SceneErrorKind::invalid, o.where,
                         "this CSG child's transform composed with its parents' overflows the 32-bit float range "
                         "or is singular");
    std::optional<CsgNode> leaf;
    try {
        std::visit(
            [&](const auto& shape) {
                using Binding = binding_of<std::decay_t<decltype(shape)>>;
                if constexpr (csg_child_binding<Binding>) leaf = Binding::csg_node(shape, m);
            },
            o.shape);
    } catch (const std::invalid_argument& e) {
        throw SceneError(d.name, SceneErrorKind::invalid, o.where, e.what());
    }
    // An inverse child is the complement of its solid: everything outside it.
    const auto inverted = [&](CsgNode n) {
        if (!o.inverse) return n;
        CsgNode c;
        c.op = CsgNode::Op::complement;
        c.children.push_back(std::move(n));
        return c;
    };
    if (leaf) {
        leaf->leaf.material = material;
        return inverted(std::move(*leaf));
    }
    const CsgDesc& c = std::get<CsgDesc>(o.shape);  // the loader and validate() admit no other child
    CsgNode n;
    n.op = c.op == CsgOp::union_ ? CsgNode::Op::union_
           : c.op == CsgOp::intersection ? CsgNode::Op::intersection : CsgNode::Op::difference;
    for (const ObjectDesc& child : c.children) n.children.push_back(csg_expression(d, child, m, material));
    return inverted(std::move(n));
}

void add_csg_row(const ObjectDesc& o, RowSink& sink) {
    const CsgNode root = csg_expression(sink.description(), o, Affine3::identity());
    sink.add<CsgKind>(make_csg(root));
}

void CsgBinding::compile(const ObjectDesc& o, const CsgDesc&, RowSink& sink) { add_csg_row(o, sink); }

// One row, and the flat allowance for each node of its expression (its children's counts).
void CsgBinding::estimate(const CsgDesc& c, PrimitiveEstimate& e) {
    PrimitiveEstimate children;
    for (const ObjectDesc& child : c.children)
        std::visit(
            [&](const auto& shape) {
                using Binding = binding_of<std::decay_t<decltype(shape)>>;
                if constexpr (has_estimate<Binding>) Binding::estimate(shape, children);
                else children.others += 1;
            },
            child.shape);
    e.others += 1 + children.triangles + children.others;
}

}  // namespace lanecast::scene
