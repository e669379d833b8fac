// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/image_rows.cpp — the whole-image rows of the accuracy report: each
// scene rendered in every accuracy mode against its robust image.
#include "tools/accuracy_report/common.hpp"

namespace lanecast::accuracy_report {

namespace {

CompiledScene load_scene_capped(const std::string& path, int max_width) {
    scene::Description d = scene::load_scene(path);
    if (d.image.width > max_width) {
        d.image.height = std::max(1, static_cast<int>(std::lround(double(d.image.height) * max_width / d.image.width)));
        d.image.width = max_width;
    }
    CompiledScene s = scene::compile(d);
    build_bvh_into(s);
    return s;
}

}  // namespace

void image_rows(const std::string& source_dir, bool quick, std::vector<ImageRow>& rows) {
    std::vector<std::string> scenes{source_dir + "/scenes/showcase.json"};
    for (const char* extra : {"/scenes/quadrics.json", "/scenes/tori.json"})
        if (std::filesystem::exists(source_dir + extra)) scenes.push_back(source_dir + extra);
    const std::filesystem::path hard = std::filesystem::path(source_dir) / "scenes" / "hard";
    if (std::filesystem::is_directory(hard)) {
        std::vector<std::string> found;
        for (const auto& e : std::filesystem::directory_iterator(hard))
            if (e.path().extension() == ".json") found.push_back(e.path().string());
        std::sort(found.begin(), found.end());
        scenes.insert(scenes.end(), found.begin(), found.end());
    }
    const std::vector<std::string> modes{"robust", "default", "fast", "default,sphere=textbook", "default,sphere=stable",
                                         "default,triangle=moller_trumbore", "default,division=newton",
                                         "default,division=estimate", "default,division=reciprocal", "default,offset=fixed", "default,interfaces=nearest", "default,quadric=textbook",
                                         "default,torus=ferrari"};
    const int max_width = quick ? 96 : 320;
    const int min_repeats = quick ? 1 : 5;
    const double min_seconds = quick ? 0.0 : 0.5;  // small scenes: repeat until the median is stable
    for (const std::string& path : scenes) {
        CompiledScene s = load_scene_capped(path, max_width);
        Framebuffer reference;
        {  // warm-up: page in the tables and the scratch memory before timing anything
            RenderOptions o;
            o.threads = 1;
            render_image(s, o, reference);
        }
        for (const std::string& mode : modes) {
            s.accuracy = parse_accuracy(mode);
            RenderOptions o;
            o.threads = 1;
            Framebuffer fb;
            std::vector<double> secs;
            double total = 0;
            for (int r = 0; r < min_repeats || (total < min_seconds && r < 200); ++r) {
                const auto t0 = Clock::now();
                render_image(s, o, fb);
                secs.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
                total += secs.back();
            }
            std::sort(secs.begin(), secs.end());
            if (mode == "robust") reference = fb;
            ImageRow row{std::filesystem::path(path).filename().string(), mode, secs[secs.size() / 2]};
            double se = 0;
            for (std::size_t i = 0; i < fb.rgb.size(); ++i) se += std::pow(double(fb.rgb[i]) - reference.rgb[i], 2);
            row.rmse = std::sqrt(se / static_cast<double>(std::max<std::size_t>(1, fb.rgb.size())));
            for (std::size_t i = 0; i < fb.hit.size(); ++i) row.hit_diff += fb.hit[i] != reference.hit[i];
            row.pixels = fb.hit.size();
            row.estimates = s.accuracy.uses_estimates();
            rows.push_back(row);
        }
    }
}

// Each glass scene at min_weight 0 (every branch to max_depth), 1/1024, 1/255 (the default), 1/128
// and 1/64: the median frame time of one thread and the error against the min_weight 0 image.
void depth_rows(const std::string& source_dir, bool quick, std::vector<DepthRow>& rows) {
    const int max_width = quick ? 96 : 320;
    const int repeats = quick ? 1 : 5;
    for (const char* name : {"/scenes/pov/glass-deep.json", "/scenes/effects/glass-touching.json", "/scenes/effects/refraction.json"}) {
        const std::string path = source_dir + name;
        if (!std::filesystem::exists(path)) continue;
        scene::Description d = scene::load_scene(path);
        if (d.image.width > max_width) {
            d.image.height = std::max(1, static_cast<int>(std::lround(double(d.image.height) * max_width / d.image.width)));
            d.image.width = max_width;
        }
        Framebuffer exhaustive;
        for (const double min_weight : {0.0, 1.0 / 1024, 1.0 / 255, 1.0 / 128, 1.0 / 64}) {
            d.render.min_weight = min_weight;
            CompiledScene s = scene::compile(d);
            build_bvh_into(s);
            RenderOptions o;
            o.threads = 1;
            Framebuffer fb;
            RayCounts rays = render_image(s, o, fb);  // warm-up, and the ray counts
            std::vector<double> secs;
            for (int r = 0; r < repeats; ++r) {
                const auto t0 = Clock::now();
                render_image(s, o, fb);
                secs.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
            }
            std::sort(secs.begin(), secs.end());
            if (min_weight == 0) exhaustive = fb;
            DepthRow row{std::filesystem::path(path).filename().string(), min_weight, secs[secs.size() / 2]};
            double se = 0;
            std::size_t over = 0;
            for (std::size_t p = 0; p + 2 < fb.rgb.size(); p += 3) {
                double worst = 0;
                for (std::size_t c = 0; c < 3; ++c) {
                    const double e = std::abs(double(fb.rgb[p + c]) - exhaustive.rgb[p + c]);
                    se += e * e;
                    worst = std::max(worst, e);
                }
                row.max_error = std::max(row.max_error, worst);
                over += worst > 1.0 / 255 ? 1 : 0;
            }
            row.rmse = std::sqrt(se / static_cast<double>(std::max<std::size_t>(1, fb.rgb.size())));
            row.over_fraction = double(over) / double(std::max<std::size_t>(1, fb.rgb.size() / 3));
            row.secondary = rays.reflection + rays.refraction;
            row.pruned = rays.pruned;
            rows.push_back(row);
        }
    }
}

}  // namespace lanecast::accuracy_report
