// SPDX-License-Identifier: Apache-2.0
// src/shapes/heightfield_format.cpp — HeightFieldBinding's scene-format type: accepted keys and parser.
//
// {"type": "height_field", "image": FILE | "heights": [[row], ...], "smooth": bool,
//  "water_level": h, "method": "grid" | "mesh"}: the unit-box height field of
// src/geometry/heightfield.hpp (the grid, the default: up to kMaxHeightGridSide samples a side)
// or of tessellate.hpp (the mesh: up to kMaxMeshHeightFieldSide). Image row 0 is the top of the
// picture and lies at z = 1 (POV-Ray: the picture's lower left corner at the origin); inline
// rows run from z = 0 upward. Part of the JSON component.
#include "src/shapes/heightfield.hpp"

#include "src/geometry/heightfield.hpp"
#include "src/geometry/tessellate.hpp"
#include "src/io/image_input.hpp"
#include "src/scene/budget.hpp"
#include "src/scene/json_walker.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace lanecast::scene {

namespace {

// " (W x D heights)" for messages.
std::string heights_of(long long a, long long b) { return " (" + std::to_string(a) + " x " + std::to_string(b) + " heights)"; }

// What a W x D field costs: the grid and its hierarchy, or the mesh, its tables and BVH share.
double grid_bytes(int width, int depth) { return height_grid_bytes(width, depth); }
double mesh_bytes(int width, int depth, bool smooth) {
    return tessellated_mesh_bytes(double(width) * depth, 2.0 * (width - 1) * (depth - 1), smooth);
}
double mesh_compiled(int width, int depth, bool smooth) {
    return mesh_compiled_bytes(2.0 * (width - 1) * (depth - 1), smooth);
}

HeightFieldDesc parse_height_field(const Fields& f) {
    const Walker& w = f.walker();
    bool smooth = false;
    if (auto n = f.find("smooth")) smooth = w.boolean(*n);
    bool grid = true;
    if (auto m = f.find("method")) {
        const std::string name = w.string(*m);
        if (name != "grid" && name != "mesh") w.fail(*m, "unknown method \"" + name + "\" (known: \"grid\", \"mesh\")");
        grid = name == "grid";
    }
    const int max_side = grid ? kMaxHeightGridSide : kMaxMeshHeightFieldSide;
    const auto charge = [&](int width, int depth, double transient) {
        const double compiled = grid ? 0.0 : mesh_compiled(width, depth, smooth);
        const double own = grid ? grid_bytes(width, depth) : mesh_bytes(width, depth, smooth);
        const std::string why = charge_memory(transient + own + compiled, "this height field" + heights_of(width, depth), compiled);
        if (!why.empty()) w.fail(f.node(), why);
    };
    const auto image = f.find("image");
    const auto rows = f.find("heights");
    if (image && rows) w.fail(*rows, "give either \"image\" or \"heights\", not both");
    if (!image && !rows) w.fail(f.node(), "a height_field needs \"image\" (a file) or \"heights\" (rows of numbers)");
    std::vector<float> heights;   // an image's
    std::vector<double> written;  // inline rows'
    int width = 0, depth = 0;
    if (image) {
        const std::string name = w.string(*image);
        if (name.empty()) w.fail(*image, "the image file name is empty");
        std::filesystem::path path(name);
        if (path.is_relative()) path = std::filesystem::path(w.source_name()).parent_path() / path;
        HeightImage img;
        try {
            const ImageSize size = read_image_size(path.string());
            if (size.width <= max_side && size.height <= max_side)
                charge(size.width, size.height, height_image_bytes(double(size.width) * double(size.height), size.channels));
            img = read_height_image(path.string(), max_side);
        } catch (const ImageInputError& e) {
            w.fail(*image, "cannot load height map '" + name + "': " + e.what());
        } catch (const std::bad_alloc&) {
            w.fail(f.node(), "out of memory while reading height map '" + name + "'");
        }
        width = img.width, depth = img.height;
        if (width < 2 || depth < 2)
            w.fail(*image, "a height map needs at least 2 x 2 pixels, got " + std::to_string(width) + " x " + std::to_string(depth));
        // Bottom picture row first (z grows up the picture): the rows reversed in place.
        heights = std::move(img.values);
        for (int j = 0; j < depth / 2; ++j)
            std::swap_ranges(heights.begin() + static_cast<std::ptrdiff_t>(j) * width,
                             heights.begin() + static_cast<std::ptrdiff_t>(j + 1) * width,
                             heights.begin() + static_cast<std::ptrdiff_t>(depth - 1 - j) * width);
        for (const float h : heights)
            if (!std::isfinite(h)) w.fail(*image, "height map '" + name + "' has a pixel that is not finite (NaN or Inf)");
    } else {
        const std::vector<Node> r = w.array(*rows);
        if (r.size() < 2) w.fail(*rows, "\"heights\" needs at least 2 rows, got " + std::to_string(r.size()));
        if (r.size() > std::size_t(max_side)) w.fail(*rows, "\"heights\" may have at most " + std::to_string(max_side) + " rows");
        depth = static_cast<int>(r.size());
        for (const Node& row : r) {
            const std::vector<Node> e = w.array(row);
            if (width == 0) {
                if (e.size() < 2) w.fail(row, "a row of \"heights\" needs at least 2 numbers, got " + std::to_string(e.size()));
                if (e.size() > std::size_t(max_side))
                    w.fail(row, "a row of \"heights\" may have at most " + std::to_string(max_side) + " numbers");
                width = static_cast<int>(e.size());
                charge(width, depth, 0);
            } else if (e.size() != static_cast<std::size_t>(width)) {
                w.fail(row, "every row of \"heights\" needs " + std::to_string(width) + " numbers (as the first), got " +
                                std::to_string(e.size()));
            }
            for (const Node& h : e) {
                const double x = w.number(h);
                if (!(std::fabs(x) <= 3.0e38)) w.fail(h, "a height must lie within +-3e38");
                written.push_back(x);
            }
        }
    }
    double water_level = -std::numeric_limits<double>::infinity();
    if (auto n = f.find("water_level")) water_level = w.number(*n);
    const Node water_node = f.find("water_level").value_or(f.node());
    HeightFieldDesc d;
    try {
        if (grid) {
            d.grid = image ? make_height_grid(heights, width, depth, water_level, smooth)
                           : make_height_grid(written, width, depth, water_level, smooth);
            if (!(d.grid->q_max >= d.grid->water)) w.fail(water_node, "the whole height field lies below water_level");
        } else {  // the mesh keeps the heights as written
            if (image) written.assign(heights.begin(), heights.end());
            d.mesh = mesh_of(height_field_mesh(written, width, depth, water_level, smooth));
            if (d.mesh.faces.empty()) w.fail(water_node, "the whole height field lies below water_level");
        }
    } catch (const std::bad_alloc&) {
        w.fail(f.node(), std::string("out of memory while ") + (grid ? "building" : "tessellating") + " this height field" +
                             heights_of(width, depth));
    }
    return d;
}

}  // namespace

std::vector<ObjectType<HeightFieldDesc>> HeightFieldBinding::object_types() {
    return {{"height_field", {"image", "heights", "smooth", "water_level", "method"}, parse_height_field}};
}

}  // namespace lanecast::scene
