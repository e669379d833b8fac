// SPDX-License-Identifier: Apache-2.0
// src/cli/main.cpp — the `lanecast` command: render, info, trace.
//
// The edges of the program live here: argument parsing (CLI11), reading the scene, reporting
// errors as one line with file, line and column and a non-zero exit status, timing each phase,
// and writing the image and the statistics. Exit status: 0 success, 1 bad input or failed output,
// 2 bad command line.
//
// Outputs (lanecast/io.hpp): every output is opened before the
// scene is compiled and the image format is checked against the image size before the render,
// so a path that cannot be written (missing or read-only directory, a directory, an unknown
// format, a size the format refuses, the image and the statistics naming the same file) fails
// with nothing rendered. Each output is then written whole or not at all: encoded in memory,
// written to a temporary file with checked writes, fsynced and renamed over the target (a full
// disk leaves the old file as it was); FIFOs, devices and the standard streams ("-",
// /dev/stdout) are written through, never replaced; a symlink keeps pointing to the replaced
// file. SIGINT, SIGTERM and SIGHUP remove the temporary files before the process dies of the
// signal. NaN pixels are an error, +Inf is the format's brightest value, and the files carry no
// wall-clock time (SOURCE_DATE_EPOCH sets one), so equal renders give equal bytes.
// `render`, `trace` (src/cli/trace_rays.hpp) and `info` use the public API only (lanecast/*.hpp);
// the accuracy spec parser names the accuracy in force. `accuracy` still reaches into the
// library's internals.
#include <lanecast/io.hpp>
#include <lanecast/query.hpp>
#include <lanecast/render.hpp>
#include <lanecast/scene_json.hpp>

#include "src/cli/statistics.hpp"
#include "src/cli/trace_rays.hpp"
#include "src/platform/cpu.hpp"
#include "src/platform/page_buffer.hpp"
#include "src/scene/load_scene.hpp"
#include "src/version.hpp"
#include "tools/accuracy_report/report.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <memory>
#include <mutex>
#include <unistd.h>

namespace lc = lanecast;

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// --max-rays: a whole number of rays in decimal or exponent form (1e10), 1 to 1e19.
std::optional<std::uint64_t> parse_ray_count(const std::string& text) {
    if (text.empty() || text.find_first_not_of("0123456789.eE+") != std::string::npos) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !(v >= 1 && v <= 1e19) || std::floor(v) != v) return std::nullopt;
    return static_cast<std::uint64_t>(v);
}

struct CommonOptions {
    std::string scene;
    std::string backend = "simd";
    int threads = 0;
    std::string stats_json;
    bool stats = false;
    bool quiet = false;
    std::string accuracy;  // --accuracy SPEC (src/geometry/accuracy.hpp); empty: the scene's setting
    lc::scene::Limits limits = lc::scene::default_limits();  // --max-memory, --max-rays
    bool max_rays_given = false;
};

// Runs `step`, turning std::bad_alloc into one line naming what was being built (the estimates
// of src/scene/budget.hpp make this rare: the budget must be above what the system can give).
template <class Step>
auto out_of_memory_as_error(const std::string& what, Step&& step) {
    try {
        return step();
    } catch (const lc::OutOfMemory& e) {  // names its own step
        throw std::runtime_error(std::string("error: ") + e.what());
    } catch (const std::bad_alloc&) {
        throw std::runtime_error("error: out of memory while " + what);
    }
}

// The outputs of a run, opened before any work; null where not asked for.
struct Outputs {
    std::unique_ptr<lc::io::OutputFile> image, stats;
};

Outputs open_outputs(const std::string& image_path, const std::string& stats_path) {
    Outputs o;
    if (!image_path.empty()) {
        lc::io::check_image_format(image_path);
        o.image = std::make_unique<lc::io::OutputFile>(image_path);
    }
    if (!stats_path.empty()) o.stats = std::make_unique<lc::io::OutputFile>(stats_path);
    if (o.image && o.stats && o.image->same_file_as(*o.stats))
        throw lc::io::OutputError(stats_path + ": error: the statistics file is the same file as the image " + image_path);
    return o;
}

lc::Backend parse_backend(const std::string& b) { return b == "scalar" ? lc::Backend::scalar : lc::Backend::simd; }

// Makes --isa (or, without it, $LANECAST_ISA) the process's instruction set: 0, or the exit
// status after one line saying why not (2: not a name; 1: this CPU cannot run it).
int select_isa(const std::string& option) {
    const char* env = std::getenv("LANECAST_ISA");
    const bool from_option = !option.empty();
    const std::string name = from_option ? option : env ? env : "auto";
    const std::string what = from_option ? "--isa " + name : "LANECAST_ISA=" + name;
    switch (lc::select_simd_isa(name.c_str())) {
        case lc::Status::ok: return 0;
        case lc::Status::cpu_unsupported:
            std::fprintf(stderr, "lanecast: error: %s: %s\n", what.c_str(),
                         name == "avx512" ? "this CPU lacks AVX-512 F, BW, DQ and VL (or this build has no avx512 target)"
                                          : "this CPU cannot run it");
            return 1;
        default:
            std::fprintf(stderr, "lanecast: error: %s: expected auto, avx512, avx2 or scalar\n", what.c_str());
            return 2;
    }
}

void report(const lc::RunStats& s, const CommonOptions& o, lc::io::OutputFile* stats_file) {
    if (stats_file) {
        std::cout.flush();  // the JSON may go to stdout too ("-"): keep the order
        std::fflush(stdout);
        stats_file->commit(lc::stats_to_json(s));
    }
    if (o.stats) std::cout << lc::stats_to_text(s);
}

// A progress bar on stderr, only when stderr is a terminal.
struct Progress {
    bool enabled;
    std::mutex mutex;
    int last = -1;
    explicit Progress(bool on) : enabled(on && ::isatty(2)) {}
    void update(std::size_t done, std::size_t total) {
        if (!enabled) return;
        const int pct = static_cast<int>(100 * done / total);
        std::lock_guard<std::mutex> lock(mutex);
        if (pct == last) return;
        last = pct;
        const int bar = pct / 4;
        std::fprintf(stderr, "\r  rendering [%.*s%*s] %3d%%", bar, "#########################", 25 - bar, "", pct);
        if (done == total) std::fprintf(stderr, "\n");
        std::fflush(stderr);
    }
};

// --max-memory, --max-rays and --width/--height as the loader's options.
lc::LoadOptions load_options(const CommonOptions& o, int width, int height) {
    lc::LoadOptions lo;
    lo.max_memory = o.limits.max_memory;
    lo.max_rays = o.limits.max_rays;
    lo.width = width;
    lo.height = height;
    return lo;
}

// --accuracy over the scene's setting: a spec starting with a mode replaces it, a spec of bare
// knob=value items applies on top of it (parse_accuracy's rule, as a string the scene takes).
std::string accuracy_over(const std::string& scene_spec, const std::string& spec) {
    if (spec.empty()) return scene_spec;
    const std::string first = spec.substr(0, spec.find(','));
    return first.find('=') == std::string::npos ? spec : scene_spec + "," + spec;
}

// The statistics every run reports, from the committed scene.
void fill_from_scene(lc::RunStats& s, const lc::Scene& scene, const lc::SceneInfo& info, const CommonOptions& o,
                     int threads) {
    const lc::RenderSettings r = scene.render_settings();
    s.scene = o.scene;
    s.backend = o.backend;
    s.isa = o.backend == "simd" ? lc::simd_isa() : "scalar";
    s.threads = threads;
    s.width = info.width;
    s.height = info.height;
    s.samples_per_pixel = r.samples_per_pixel;
    s.effects = info.effects;
    s.accuracy = r.accuracy;  // a mode's name, or every knob of a custom setting
    s.accel.present = info.bvh;
    s.accel.build_seconds = info.build_seconds;
    s.accel.nodes = info.bvh_nodes;
    s.accel.leaves = info.bvh_leaves;
    s.accel.primitives = info.bvh_primitives;
    s.accel.memory_bytes = info.bvh_bytes;
}

int run_render(const CommonOptions& o, std::string output, int width, int height) {
    const auto t_start = Clock::now();
    if (output.empty()) output = std::filesystem::path(o.scene).stem().string() + ".png";
    Outputs outputs = open_outputs(output, o.stats_json);
    const int threads = o.threads > 0 ? o.threads : lc::hardware_threads();

    lc::Scene scene =
        out_of_memory_as_error("loading " + o.scene, [&] { return lc::load_file(o.scene, load_options(o, width, height)); });
    lc::RenderSettings settings = scene.render_settings();
    lc::io::check_image_size(output, settings.width, settings.height);  // before anything is compiled
    if (!o.accuracy.empty()) {
        settings.accuracy = accuracy_over(settings.accuracy, o.accuracy);
        scene.set_render_settings(settings);
    }
    out_of_memory_as_error("compiling " + o.scene + " and building its BVH", [&] { scene.commit({threads}); });
    const lc::SceneInfo info = scene.info();
    const double load_seconds = seconds_since(t_start) - info.build_seconds;

    // Pixels and primary data, first touched by the rendering threads (no serial zeroing).
    const std::size_t pixels = static_cast<std::size_t>(info.width) * static_cast<std::size_t>(info.height);
    const std::string rendering = "rendering " + std::to_string(info.width) + " x " + std::to_string(info.height) + " pixels";
    // On huge pages where the kernel allows (src/platform/page_buffer.hpp): far fewer page faults.
    // PNG is encoded from the sRGB bytes themselves: rendered straight into them, a quarter of
    // the floats' memory to fault in.
    const bool srgb8 = lc::io::takes_srgb8(output);
    auto rgb = out_of_memory_as_error(rendering, [&] { return lc::platform::make_page_buffer<float>(srgb8 ? 0 : 3 * pixels); });
    auto rgb8 = out_of_memory_as_error(rendering, [&] { return lc::platform::make_page_buffer<unsigned char>(srgb8 ? 3 * pixels : 0); });
    auto depth = out_of_memory_as_error(rendering, [&] { return lc::platform::make_page_buffer<float>(pixels); });
    auto hit = out_of_memory_as_error(rendering, [&] { return lc::platform::make_page_buffer<std::uint8_t>(pixels); });
    lc::ImageOptions ro;
    ro.backend = parse_backend(o.backend);
    ro.threads = threads;
    ro.primary = {depth.get(), static_cast<std::size_t>(info.width) * sizeof(float), hit.get(),
                  static_cast<std::size_t>(info.width), 0, 0};
    Progress progress(!o.quiet);
    ro.progress = [&](std::size_t d, std::size_t t) { progress.update(d, t); };
    const lc::ImageView view = srgb8 ? lc::ImageView{rgb8.get(), static_cast<std::size_t>(info.width) * 3, lc::PixelFormat::rgb8_srgb, 0, 0}
                                     : lc::ImageView{rgb.get(), static_cast<std::size_t>(info.width) * 3 * sizeof(float),
                                                     lc::PixelFormat::rgb_f32, 0, 0};
    lc::RayCounts rays;
    const auto t_render = Clock::now();
    const lc::Status status = lc::render_image(scene, view, ro, &rays);
    if (status == lc::Status::out_of_memory) throw std::runtime_error("error: out of memory while " + rendering);
    if (status != lc::Status::ok) throw std::runtime_error(std::string("error: the render failed: ") + lc::status_name(status));
    const double render_seconds = seconds_since(t_render);

    const auto t_write = Clock::now();
    const std::vector<unsigned char> image = out_of_memory_as_error(
        "encoding " + output, [&] {
            return srgb8 ? lc::io::encode_image_srgb8(rgb8.get(), info.width, info.height, output)
                         : lc::io::encode_image(rgb.get(), info.width, info.height, output);
        });
    outputs.image->commit({reinterpret_cast<const char*>(image.data()), image.size()});
    const double write_seconds = seconds_since(t_write);

    lc::RunStats s;
    fill_from_scene(s, scene, info, o, threads);
    s.rays = rays;
    for (std::size_t i = 0; i < pixels; ++i)  // in pixel order, in double: the statistics' checksum
        if (hit[i]) {
            ++s.primary_hits;
            s.primary_sum_t += static_cast<double>(depth[i]);
        }
    s.seconds = {load_seconds, info.build_seconds, render_seconds, write_seconds, seconds_since(t_start)};
    s.mrays_per_second = render_seconds > 0 ? double(rays.total()) / render_seconds * 1e-6 : 0.0;
    s.output = output;
    report(s, o, outputs.stats.get());
    if (!o.quiet && !o.stats)
        std::fprintf(stderr, "lanecast: wrote %s (%d x %d) in %.3f s\n", output.c_str(), info.width, info.height,
                     s.seconds.total);
    return 0;
}

int run_trace(const CommonOptions& o, const std::string& kind, int repeat, int width, int height) {
    const auto t_start = Clock::now();
    Outputs outputs = open_outputs("", o.stats_json);
    lc::cli::TraceRunOptions to;
    to.backend = parse_backend(o.backend);
    to.shadow = kind == "shadow";
    to.threads = o.threads > 0 ? o.threads : 1;
    to.repeat = repeat;
    lc::LoadOptions lo = load_options(o, width, height);
    // trace casts one generation of primary or shadow rays, not a render: the render's ray
    // estimate applies only when --max-rays asks for it.
    if (!o.max_rays_given) lo.max_rays = std::numeric_limits<std::uint64_t>::max();
    lc::Scene scene = out_of_memory_as_error("loading " + o.scene, [&] { return lc::load_file(o.scene, lo); });
    if (!o.accuracy.empty()) {
        lc::RenderSettings settings = scene.render_settings();
        settings.accuracy = accuracy_over(settings.accuracy, o.accuracy);
        scene.set_render_settings(settings);
    }
    out_of_memory_as_error("compiling " + o.scene + " and building its BVH", [&] { scene.commit({to.threads}); });
    const lc::SceneInfo info = scene.info();
    const double load_seconds = seconds_since(t_start) - info.build_seconds;
    const lc::cli::TraceRun r = out_of_memory_as_error("tracing " + o.scene, [&] { return lc::cli::trace_rays(scene, to); });

    lc::RunStats s;
    s.mode = "trace";
    fill_from_scene(s, scene, info, o, to.threads);
    s.ray_kind = kind;
    s.repeat = repeat;
    if (to.shadow)
        s.rays.shadow = r.rays;
    else
        s.rays.primary = r.rays;
    s.primary_hits = r.hits;
    s.primary_sum_t = r.sum_t;
    s.sum_prim = r.sum_prim;
    s.occluded = r.occluded;
    s.repeat_seconds = r.seconds;
    const double median = r.median_seconds();
    s.seconds = {load_seconds, info.build_seconds, median, 0.0, seconds_since(t_start)};
    s.mrays_per_second = median > 0 ? double(r.rays) / median * 1e-6 : 0.0;
    report(s, o, outputs.stats.get());
    if (!o.quiet)
        std::printf("%s %s rays: %llu rays, median %.4f s over %d, %.2f Mrays/s; hits %llu, sum t %.9f, sum prim %llu%s\n",
                    o.scene.c_str(), kind.c_str(), static_cast<unsigned long long>(r.rays), median, repeat,
                    s.mrays_per_second, static_cast<unsigned long long>(r.hits), r.sum_t,
                    static_cast<unsigned long long>(r.sum_prim),
                    to.shadow ? (", occluded " + std::to_string(r.occluded)).c_str() : "");
    return 0;
}

int run_info(const std::string& path, const lc::scene::Limits& limits) {
    lc::LoadOptions lo;
    lo.max_memory = limits.max_memory;
    lo.max_rays = limits.max_rays;
    lc::Scene scene = out_of_memory_as_error("loading " + path, [&] { return lc::load_file(path, lo); });
    out_of_memory_as_error("compiling " + path, [&] { scene.commit(); });
    const lc::SceneInfo info = scene.info();
    std::printf("scene      %s\n", path.c_str());
    std::printf("image      %d x %d\n", info.width, info.height);
    std::printf("isa        %s\n", lc::simd_isa());
    std::printf("primitives\n");
    std::size_t total = 0;
    for (const auto& kind : info.primitives) {
        std::printf("  %-20s %zu%s\n", kind.kind.c_str(), kind.count, kind.bounded ? "" : " (unbounded)");
        total += kind.count;
    }
    std::printf("  %-20s %zu\n", "total", total);
    int lights = 0;
    for (const auto& kind : info.lights) lights += kind.second;
    std::printf("lights     %d (%d casting shadows)\n", lights, info.shadowing_lights);
    for (const auto& kind : info.lights) std::printf("  %-16s %d\n", kind.first.c_str(), kind.second);
    std::printf("materials  %zu\n", info.materials);
    std::printf("effects   ");
    for (const auto& e : info.effects) std::printf(" %s", e.c_str());
    if (info.effects.empty()) std::printf(" (none)");
    std::printf("\n");
    if (info.bounded)
        std::printf("bounds     (%g, %g, %g) - (%g, %g, %g)\n", info.bounds_min.x, info.bounds_min.y, info.bounds_min.z,
                    info.bounds_max.x, info.bounds_max.y, info.bounds_max.z);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (!lc::platform::cpu_supported()) {
        std::fprintf(stderr, "lanecast: error: this CPU lacks %s, which this build requires\n", lc::platform::required_isa());
        return 1;
    }
    CLI::App app{"lanecast: a data-oriented SIMD ray caster", "lanecast"};
    app.set_version_flag("--version", std::string("lanecast ") + lc::kVersionString);
    app.require_subcommand(1);

    CommonOptions common;
    std::string output, rays_kind = "primary";
    int width = 0, height = 0, repeat = 5;
    // --max-memory SIZE and --max-rays N (src/scene/budget.hpp), on render, trace and info.
    std::string max_memory, max_rays;
    const auto add_limits = [&](CLI::App* sub) {
        sub->add_option("--max-memory", max_memory,
                        "memory budget: 512M, 4G, ... or bytes (default: half of physical memory, or $LANECAST_MAX_MEMORY)")
            ->check([](const std::string& v) {
                return lc::scene::parse_size(v) ? std::string() : std::string("expected a size such as 512M, 4G or bytes");
            });
        sub->add_option("--max-rays", max_rays, "most rays a render may trace: 5e9, 20000000000, ... (default 1e10)")
            ->check([](const std::string& v) {
                return parse_ray_count(v) ? std::string() : std::string("expected a whole number of rays, 1 to 1e19");
            });
    };
    auto add_common = [&](CLI::App* sub, bool with_image_size) {
        sub->add_option("scene", common.scene, "scene file (JSON, see docs/scene-format.md)")->required();
        sub->add_option("--threads", common.threads, "threads to use (0: all hardware threads; trace: 1)")
            ->check(CLI::Range(0, 1024));
        sub->add_option("--backend", common.backend, "simd (the lanes of --isa: 16 with avx512, 8 with avx2) or scalar (the same kernels on float)")
            ->check(CLI::IsMember({"simd", "scalar"}));
        sub->add_option("--accuracy", common.accuracy,
                        "kernel variants: fast|default|robust[,knob=value...] (docs/accuracy/README.md)")
            ->check([](const std::string& spec) {
                try {
                    lc::parse_accuracy(spec);
                    return std::string();
                } catch (const std::invalid_argument& e) {
                    return std::string(e.what());
                }
            });
        sub->add_flag("--stats", common.stats, "print a summary of the statistics");
        sub->add_option("--stats-json", common.stats_json, "write the statistics as JSON to FILE");
        sub->add_flag("--quiet,-q", common.quiet, "print nothing but errors");
        add_limits(sub);
        if (with_image_size) {
            sub->add_option("--width", width, "image width in pixels (overrides the scene)")->check(CLI::Range(1, 16384));
            sub->add_option("--height", height, "image height in pixels (overrides the scene)")->check(CLI::Range(1, 16384));
        }
    };
    CLI::App* render = app.add_subcommand("render", "render a scene to an image");
    add_common(render, true);
    render->add_option("-o,--output", output, "output image; format by extension (png, exr, tif, jpg); default SCENE.png");

    CLI::App* trace = app.add_subcommand("trace", "cast primary or shadow rays only and report throughput and checksums");
    add_common(trace, true);
    trace->add_option("--rays", rays_kind, "primary or shadow")->check(CLI::IsMember({"primary", "shadow"}));
    trace->add_option("--repeat", repeat, "repetitions; the median is reported")->check(CLI::Range(1, 1000));

    std::string info_scene;
    CLI::App* info = app.add_subcommand("info", "count primitives and lights and list the effects a scene needs");
    info->add_option("scene", info_scene, "scene file")->required();
    add_limits(info);
    // --isa on render, trace and info; without it $LANECAST_ISA, else auto (src/platform/cpu.hpp).
    std::string isa;
    for (CLI::App* sub : {render, trace, info})
        sub->add_option("--isa", isa, "instruction set of the simd backend: auto (the widest this CPU runs), avx512, avx2 or scalar")
            ->check(CLI::IsMember({"auto", "avx512", "avx2", "scalar"}));

    lc::AccuracyReportOptions accuracy_report;
    CLI::App* accuracy = app.add_subcommand(
        "accuracy", "measure every accuracy variant (time, hit/miss disagreement, t and normal error, image RMSE)");
    accuracy->add_option("-o,--output", accuracy_report.output_dir, "output directory (README.md, CSVs, PNG plots)")
        ->required();
    accuracy->add_option("--root", accuracy_report.source_dir, "source tree holding scenes/ (default: .)");
    accuracy->add_flag("--quick", accuracy_report.quick, "fewer rays, repeats and pixels (a smoke test)");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : 2;
    }

    if (const int status = select_isa(isa); status != 0) return status;
    if (!max_memory.empty()) common.limits.max_memory = *lc::scene::parse_size(max_memory);
    if (!max_rays.empty()) common.limits.max_rays = *parse_ray_count(max_rays);
    common.max_rays_given = trace->count("--max-rays") > 0;
    try {
        if (*render) return run_render(common, output, width, height);
        if (*trace) return run_trace(common, rays_kind, repeat, width, height);
        if (*info) return run_info(info_scene, common.limits);
        if (*accuracy) return lc::run_accuracy_report(accuracy_report);
    } catch (const lc::Error& e) {  // already "FILE:LINE:COLUMN: error: ..."
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const lc::io::OutputError& e) {  // already "PATH: error: ..."
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "lanecast: %s\n", e.what());
        return 1;
    }
    return 2;
}
