// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/report.cpp — the measurements behind `lanecast accuracy -o DIR` (report.hpp).
//
// Method. Each ray set is a seeded list of (ray, primitive) pairs; every variant runs on exactly the
// same float inputs. The oracle evaluates the same pairs in long double (64-bit significand: the
// products of float inputs are exact, the rest carries ~2^-64 relative error), so "error" means the
// kernel's own rounding, not the inputs'. Hit/miss disagreements are counted only outside a
// silhouette band, the region where the answer is decided by less than the kernel's derived
// error bound and either answer is acceptable (the "exempt band"):
//   spheres    |rho / r - 1| <= 64 u (1 + |o - c| / r)   (rho: oracle distance of the line from c;
//              the stable kernels' discriminant error is ~6 u |o - c| / r)
//   triangles  |min barycentric| <= 256 u (1 + |o - v0| / size) / |cos|   (cos: ray vs the plane's
//              normal; a grazing ray's crossing point moves by its t error / |cos|)
// Timing: one thread, 8-wide floatv (4-wide doublev, or one lane for the scalar rows), the kernel
// plus its closest-hit acceptance (t >= t_min, the nearer valid root) summed into a sink so the
// compiler keeps it; best of R repeats over the whole set, divided by the number of pairs.
#include "tools/accuracy_report/report.hpp"

#include "tools/accuracy_report/common.hpp"

namespace lanecast {

using namespace accuracy_report;

namespace {

// ---- output -----------------------------------------------------------------------------------

std::string fmt(double x, const char* f = "%.3g") {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, x);
    return buf;
}

void write_file(const std::filesystem::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(p.string() + ": error: cannot write");
}

std::string utc_date() {
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    return buf;
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    return "unknown CPU";
}

// Worst disagreement rate over the sets, and the uniform set's ns per test, for one variant.
struct Summary {
    std::string kernel, variant, lanes;
    double ns_uniform = 0, ns_mean = 0, worst_rate = 0, worst_max_rel_t = 0, median_rel_t_uniform = 0;
    int sets = 0;
};
std::vector<Summary> summarize(const std::vector<Row>& rows) {
    std::vector<Summary> out;
    for (const Row& r : rows) {
        auto it = std::find_if(out.begin(), out.end(), [&](const Summary& s) {
            return s.kernel == r.kernel && s.variant == r.variant && s.lanes == r.lanes;
        });
        if (it == out.end()) {
            out.push_back({r.kernel, r.variant, r.lanes});
            it = out.end() - 1;
        }
        if (r.set == "uniform") it->ns_uniform = r.ns_per_test, it->median_rel_t_uniform = r.median_rel_t;
        it->ns_mean += r.ns_per_test;
        it->sets += 1;
        it->worst_rate = std::max(it->worst_rate, r.rate());
        it->worst_max_rel_t = std::max(it->worst_max_rel_t, r.max_rel_t);
    }
    for (Summary& s : out) s.ns_mean /= std::max(1, s.sets);
    return out;
}

bool is_default(const Summary& s) { return s.variant.find("(default)") != std::string::npos && s.lanes == "float x8"; }

}  // namespace

int run_accuracy_report(const AccuracyReportOptions& options) {
    const auto t_start = Clock::now();
    const std::filesystem::path dir(options.output_dir);
    std::filesystem::create_directories(dir);

    std::vector<Row> rows;
    kernel_rows(options.quick, rows);
    quadric_torus_rows(options.quick, rows);
    poly_rows(options.quick, rows);
    patch_rows(options.quick, rows);
    const double kernel_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
    std::vector<ImageRow> images;
    image_rows(options.source_dir, options.quick, images);
    std::vector<DepthRow> depths;
    depth_rows(options.source_dir, options.quick, depths);
    const double total_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
    const std::vector<Summary> sums = summarize(rows);

    // CSVs.
    std::ostringstream kcsv;
    kcsv << "kernel,variant,lanes,ray_set,ns_per_test,checked,in_band,disagreements,disagreement_rate,median_rel_t,"
            "max_rel_t,max_normal_angle_rad\n";
    for (const Row& r : rows)
        kcsv << r.kernel << ",\"" << r.variant << "\"," << r.lanes << "," << r.set << "," << fmt(r.ns_per_test, "%.4f")
             << "," << r.checked << "," << r.band << "," << r.disagree << "," << fmt(r.rate(), "%.3e") << ","
             << fmt(r.median_rel_t, "%.3e") << "," << fmt(r.max_rel_t, "%.3e") << ","
             << (r.max_normal_rad < 0 ? std::string("n/a") : fmt(r.max_normal_rad, "%.3e")) << "\n";
    write_file(dir / "kernels.csv", kcsv.str());
    std::ostringstream icsv;
    icsv << "scene,mode,seconds,rmse_vs_robust,primary_hit_differences,pixels,uses_estimates\n";
    for (const ImageRow& r : images)
        icsv << r.scene << ",\"" << r.mode << "\"," << fmt(r.seconds, "%.4f") << "," << fmt(r.rmse, "%.3e") << ","
             << r.hit_diff << "," << r.pixels << "," << (r.estimates ? "yes" : "no") << "\n";
    write_file(dir / "images.csv", icsv.str());

    // Plots: one panel per kernel (per scene for images), every point labelled with its variant, the
    // default drawn larger and red. Exact results (zero error) cannot sit on a log axis: they are
    // drawn in a band below the stated floor, staggered so their labels do not stack.
    struct Point {
        double x, y;
        std::string label;
        bool highlight;
    };
    struct Panel {
        std::string title;
        std::vector<Point> points;
    };
    std::vector<Panel> kpanels, ipanels;
    const auto panel_of = [](std::vector<Panel>& panels, const std::string& title) -> Panel& {
        for (Panel& p : panels)
            if (p.title == title) return p;
        panels.push_back({title, {}});
        return panels.back();
    };
    for (const Summary& s : sums)
        panel_of(kpanels, s.kernel)
            .points.push_back({s.ns_mean, s.worst_rate,
                               s.variant + (s.lanes == "float x8" ? std::string() : " [" + s.lanes + "]"), is_default(s)});
    for (const ImageRow& r : images)
        if (r.mode != "robust")
            panel_of(ipanels, r.scene)
                .points.push_back({r.seconds, r.rmse, r.mode.rfind("default,", 0) == 0 ? "+ " + r.mode.substr(8) : r.mode,
                                   r.mode == "default"});
    // The floor: a decade below the smallest non-zero value, so every measured point sits above it.
    const auto floor_of = [](const std::vector<Panel>& panels) {
        double lo = 1e-3;
        for (const Panel& p : panels)
            for (const Point& q : p.points)
                if (q.y > 0) lo = std::min(lo, q.y);
        return std::pow(10.0, std::floor(std::log10(lo)) - 1);
    };
    const auto gp = [&](const std::string& name, std::vector<Panel> panels, const std::string& xlabel,
                        const std::string& ylabel, const std::string& title) {
        const double floor = floor_of(panels), band_lo = floor / 1000, zero_y = floor / 30;
        const std::size_t cols = panels.size() <= 4 ? 2 : 3, rowsn = (panels.size() + cols - 1) / cols;
        // Label placement works in the panel's pixels (the plot area is about 560 x 360 of each
        // 700 x 520 panel; an 8-point character is about 5.5 x 12 px).
        constexpr double kW = 560, kH = 360, kChar = 5.5, kLine = 12;
        std::ostringstream g;
        g << "set terminal pngcairo size " << 700 * cols << "," << 520 * rowsn + 60 << " font ',10' noenhanced\n"
          << "set output '" << name << ".png'\n"
          << "set multiplot layout " << rowsn << "," << cols << " title '" << title << "' font ',13'\n"
          << "set logscale xy\nset grid\nunset key\nset format y '%.0e'\n"
          << "set xtics (";
        for (int e = -5, first = 1; e <= 4; ++e)
            for (int m : {1, 2, 5}) g << (first ? "" : ", ") << m << "e" << e, first = 0;
        g << ")\nset format x '%g'\n"
          << "set xlabel '" << xlabel << "'\nset ylabel '" << ylabel << "'\n"
          << "set yrange [" << band_lo << ":1]\n"
          << "set ytics (";
        // Decades from the floor up, and one tick naming the band below it.
        for (double y = floor; y <= 1.5; y *= 10) g << "'" << fmt(y, "%.0e") << "' " << fmt(y, "%.0e") << ", ";
        g << "'exact (0)' " << zero_y << ")\n"
          << "set arrow 1 from graph 0, first " << floor << " to graph 1, first " << floor << " nohead dt 2 lc rgb 'gray40'\n";
        for (Panel& p : panels) {
            std::sort(p.points.begin(), p.points.end(), [](const Point& a, const Point& b) { return a.x < b.x; });
            double xmin = p.points.front().x, xmax = p.points.front().x;
            for (const Point& q : p.points) xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x);
            // The x range leaves room right of every point for its label (width w px needs the point
            // at most kW - 6 - w px from the left edge).
            const double x0 = std::log10(xmin / 1.3);
            double x1 = std::log10(xmin * 4);
            for (const Point& q : p.points) {
                const double w = std::min(kW - 60, kChar * double(q.label.size()));
                x1 = std::max(x1, x0 + (std::log10(q.x * 1.1) - x0) * kW / (kW - 6 - w));
            }
            const double y0 = std::log10(band_lo), y1 = 0;
            // Zero-error points: five levels inside the band, cycling in x order.
            std::vector<double> ys;
            int zeros = 0;
            for (const Point& q : p.points)
                ys.push_back(q.y > 0 ? std::max(q.y, floor) : zero_y * std::pow(10.0, 0.4 * double(zeros++ % 5) - 1.0));
            // Greedy: each label takes the first of a few positions (right of its point, then
            // shifted down or up by a line, then left of it) that overlaps no label placed so far.
            struct Box {
                double l, b, r, t;
            };
            std::vector<Box> placed;
            for (std::size_t i = 0; i < p.points.size(); ++i) {
                const double px = (std::log10(p.points[i].x) - x0) / (x1 - x0) * kW;
                const double py = (std::log10(ys[i]) - y0) / (y1 - y0) * kH;
                placed.push_back({px - 4, py - 4, px + 4, py + 4});
            }
            g << "unset label\nset label 1 'floor " << fmt(floor, "%.0e")
              << ": points below it are exact (zero), staggered apart' at graph 0.02, first " << floor * 1.6
              << " font ',8' tc rgb 'gray40'\n";
            for (std::size_t i = 0; i < p.points.size(); ++i) {
                const double px = (std::log10(p.points[i].x) - x0) / (x1 - x0) * kW;
                const double py = (std::log10(ys[i]) - y0) / (y1 - y0) * kH;
                const double w = kChar * double(p.points[i].label.size());
                const std::pair<double, double> tries[] = {{1, 0},  {1, -1}, {1, 1},  {-1, 0}, {1, -2},  {1, 2},
                                                           {-1, -1}, {-1, 1}, {1, -3}, {1, 3},  {-1, -2}, {-1, 2}};
                double dx = 1, dy = 0;
                bool have_fallback = false;
                for (const auto& [sx, sy] : tries) {
                    const double l = sx > 0 ? px + 6 : px - 6 - w, bb = py + sy * kLine - kLine / 2;
                    const Box box{l, bb, l + w, bb + kLine};
                    const bool fits = box.l >= 0 && box.r <= kW && box.b >= 0 && box.t <= kH;
                    const bool clear = std::none_of(placed.begin(), placed.end(), [&](const Box& o) {
                        return box.l < o.r && o.l < box.r && box.b < o.t && o.b < box.t;
                    });
                    if (fits && !have_fallback) dx = sx, dy = sy, have_fallback = true;  // in bounds, overlapping
                    if (fits && clear) {
                        dx = sx, dy = sy;
                        break;
                    }
                }
                const double l = dx > 0 ? px + 6 : px - 6 - w, bb = py + dy * kLine - kLine / 2;
                placed.push_back({l, bb, l + w, bb + kLine});
                g << "set label " << i + 2 << " \"" << p.points[i].label << "\" at first " << fmt(p.points[i].x, "%.6g")
                  << ", first " << fmt(ys[i], "%.6g") << (dx > 0 ? " left" : " right") << " offset "
                  << (dx > 0 ? 0.8 : -0.8) << "," << dy << " font ',8' tc rgb '" << (p.points[i].highlight ? "#b01010" : "gray10")
                  << "'\n";
            }
            g << "set title '" << p.title << "' font ',12'\n"
              << "set xrange [" << fmt(std::pow(10.0, x0), "%.6g") << ":" << fmt(std::pow(10.0, x1), "%.6g") << "]\n"
              << "plot '-' using 1:2 with points pt 7 ps 1.3 lc rgb '#3060c0', "
                 "'-' using 1:2 with points pt 9 ps 2.6 lc rgb '#d02020'\n";
            for (int pass = 0; pass < 2; ++pass) {
                for (std::size_t i = 0; i < p.points.size(); ++i)
                    if (p.points[i].highlight == (pass == 1)) g << fmt(p.points[i].x, "%.6g") << " " << fmt(ys[i], "%.6g") << "\n";
                if (std::none_of(p.points.begin(), p.points.end(), [&](const Point& q) { return q.highlight == (pass == 1); }))
                    g << "1e30 1e30\n";
                g << "e\n";
            }
        }
        g << "unset multiplot\n";
        write_file(dir / (name + ".gp"), g.str());
        if (!options.plots) return false;
        const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + name + ".gp' 2>/dev/null";
        return std::system(cmd.c_str()) == 0;
    };
    const bool plot1 = gp("kernel_error_vs_time", kpanels, "ns per ray-primitive test (mean over the ray sets)",
                          "worst hit/miss disagreement rate",
                          "Kernels: error against time, one point per variant (float x8 lanes unless named; red: the default)");
    const bool plot2 = gp("image_error_vs_time", ipanels, "seconds per frame (1 thread)", "RMSE against the robust render",
                          "Images: error against time, one point per accuracy mode or knob change (red: the default)");

    // The bars: the default's disagreement per set, and its cost against the fastest variant
    // (float lanes) whose worst disagreement is <= 1e-3.
    std::ostringstream md;
    md << "# What accuracy costs in time\n\n"
       << "Generated by `lanecast accuracy" << (options.quick ? " --quick" : "") << " -o " << options.output_dir
       << "` (bench/report.sh runs it) on " << utc_date() << ", " << cpu_model() << " in " << fmt(total_seconds, "%.1f") << " s (kernels " << fmt(kernel_seconds, "%.1f")
       << " s). Method and bands: tools/accuracy_report/report.cpp; knobs: src/geometry/accuracy.hpp. One thread; the machine "
          "was shared, so timings carry a few per cent of noise.\n\n";
    md << "Regenerate from the repository root with `build/lanecast accuracy -o docs/accuracy` (add `--quick` for a "
          "smoke test). Select variants per scene with `\"render\": {\"accuracy\": \"robust\"}` or on the command "
          "line, e.g. `lanecast render scene.json --accuracy default,sphere=textbook,triangle=moller_trumbore`.\n\n"
       << "| knob | variants (default first) | what it changes |\n| --- | --- | --- |\n"
       << "| sphere | stable_fma, textbook, stable, compensated | discriminant (b^2 - ac vs Hearn-Baker perpendicular, "
          "plain or fma) and near root (citardauq; compensated c = f.f - r^2) |\n"
       << "| triangle | watertight, moller_trumbore | Woop-Benthin-Wald sheared edge functions vs Moller-Trumbore |\n"
       << "| division | exact, newton, estimate, reciprocal | kernels' divisions: exact, rcp estimate + 1 Newton "
          "step, raw rcp estimate (estimates: not bitwise scalar == SIMD), one exact 1/x times each numerator |\n"
       << "| offset | relative, fixed | shadow-ray origin: scale-relative offset vs fixed 1e-4 |\n"
       << "| interfaces | merged, nearest | touching transparent solids: the interface rule (src/render/interfaces.hpp) "
          "vs the plain closest hit |\n"
       << "| quadric | stable, textbook | quadric root formula (wired in by the quadric kernel's own policy "
          "parameter) |\n"
       << "| torus | isolate, ferrari | quartic solver (likewise) |\n\n"
       << "Modes: `default`; `fast` = sphere=textbook, triangle=moller_trumbore, division=estimate, offset=fixed, "
          "interfaces=nearest, "
          "quadric=textbook, torus=ferrari; `robust` = default with sphere=compensated. Lane precision (float x8, "
          "double x4, scalar float, scalar double) is measured per kernel below; the renderer runs float lanes.\n\n";
    md << "Silhouette bands (pairs excluded from the hit/miss count): spheres |rho/r - 1| <= 64u(1 + |o-c|/r), "
          "triangles |min barycentric| <= 256u(1 + |o-v0|/size)/|cos(ray, normal)|, quadrics |b^2 - ac| <= 64u(B^2 + "
          "|a|C) (B, C: sums of the magnitudes of the terms of b and c), tori: misses whose closest approach to the "
          "core circle is within 1e-3 r + 64u|o| of r, polynomial surfaces: misses whose distance estimate |f| / "
          "|grad f| comes within 1e-5 of the clip box's size (tools/accuracy_report/poly_rows.cpp); u = 2^-24. The "
          "oracle is long double on the same float inputs. The poly kernel has no knob: it computes in double (float "
          "lanes widened), and its float variant is measured to show why. Bicubic patches: one wavy patch intersected "
          "directly (the default) and tessellated to 1e-3, 1e-4 and 1e-5 of its size, each traced through its BVH "
          "(ns/test is a ray's whole cost against the patch); band: misses where the ray's height over the patch "
          "comes within 1e-5 of its size (tools/accuracy_report/patch_rows.cpp).\n\n";
    md << "Quadrics have no origin shift: for far rays c = Q(o - center) carries an error ~u |o - center|^2, so "
          "their band (which scales with it) holds most of the far set; an origin move to the closest approach (as "
          "the torus kernel does) would shrink it. Triangle per-pair sets include the per-ray set-up in ns/test; the "
          "closed-mesh set amortises it over 2400 triangles.\n\n";
    md << "![kernels](kernel_error_vs_time.png)\n\n![images](image_error_vs_time.png)\n\n";
    if (!plot1 || !plot2) md << "(gnuplot failed or was skipped: the .gp scripts, with their data inline, are next to this file.)\n\n";

    md << "## Bars\n\n";
    for (const char* kernel : {"sphere", "triangle", "quadric", "torus"}) {
        const Summary* def = nullptr;
        const Summary* fastest = nullptr;
        for (const Summary& s : sums) {
            if (s.kernel != kernel) continue;
            if (is_default(s)) def = &s;
            if (s.lanes == "float x8" && s.worst_rate <= 1e-3 && (!fastest || s.ns_mean < fastest->ns_mean)) fastest = &s;
        }
        if (!def || !fastest) continue;
        double worst_default = 0;
        std::string worst_set;
        for (const Row& r : rows)
            if (r.kernel == kernel && r.variant == def->variant && r.lanes == def->lanes && r.rate() >= worst_default)
                worst_default = r.rate(), worst_set = r.set;
        const double overhead = def->ns_mean / fastest->ns_mean - 1.0;
        md << "- **" << kernel << "**: default `" << def->variant << "` worst disagreement rate " << fmt(worst_default, "%.2e")
           << " (" << worst_set << ") " << (worst_default <= 1e-5 ? "<= 1e-5: **met**" : "> 1e-5: **not met**")
           << "; fastest variant with worst rate <= 1e-3: `" << fastest->variant << "` at " << fmt(fastest->ns_mean, "%.2f")
           << " ns/test vs the default's " << fmt(def->ns_mean, "%.2f") << " ns/test: the default costs "
           << fmt(100.0 * overhead, "%+.1f") << "% " << (overhead <= 0.15 ? "(<= 15%: **met**)" : "(> 15%: **not met**)")
           << ".\n";
    }
    md << "\nNoise: every figure above comes from this one run on a shared machine; compare variants with each "
          "other, not with another run, and read differences of a few tens of per cent between close variants as "
          "noise.\n";
    md << "\n## Kernels: per variant (worst over the ray sets)\n\n"
       << "| kernel | variant | lanes | ns/test (uniform) | ns/test (mean) | worst disagreement | median rel. t error (uniform) | worst max rel. t error |\n"
       << "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |\n";
    for (const Summary& s : sums)
        md << "| " << s.kernel << " | " << s.variant << " | " << s.lanes << " | " << fmt(s.ns_uniform, "%.2f") << " | "
           << fmt(s.ns_mean, "%.2f") << " | " << fmt(s.worst_rate, "%.2e") << " | " << fmt(s.median_rel_t_uniform, "%.2e")
           << " | " << fmt(s.worst_max_rel_t, "%.2e") << " |\n";
    md << "\n## Kernels: per ray set\n\n"
       << "| kernel | variant | lanes | set | ns/test | checked | in band | disagree | rate | median rel. t | max rel. t | max normal angle (rad) |\n"
       << "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const Row& r : rows)
        md << "| " << r.kernel << " | " << r.variant << " | " << r.lanes << " | " << r.set << " | " << fmt(r.ns_per_test, "%.2f")
           << " | " << r.checked << " | " << r.band << " | " << r.disagree << " | " << fmt(r.rate(), "%.2e") << " | "
           << fmt(r.median_rel_t, "%.2e") << " | " << fmt(r.max_rel_t, "%.2e") << " | "
           << (r.max_normal_rad < 0 ? std::string("n/a") : fmt(r.max_normal_rad, "%.2e")) << " |\n";
    md << "\n## Images: time against error (reference: the robust mode's render)\n\n"
       << "| scene | mode | seconds/frame | RMSE | primary hit/miss pixels differing | estimates |\n"
       << "| --- | --- | ---: | ---: | ---: | --- |\n";
    for (const ImageRow& r : images)
        md << "| " << r.scene << " | " << r.mode << " | " << fmt(r.seconds, "%.4f") << " | " << fmt(r.rmse, "%.2e") << " | "
           << r.hit_diff << " / " << r.pixels << " | " << (r.estimates ? "yes (not bitwise scalar == SIMD)" : "no") << " |\n";
    md << "\n## Adaptive depth: time against error (reference: the min_weight 0 render)\n\n"
       << "render.min_weight leaves out a reflected or refracted ray whose weight is below it, while the weight its "
          "pixel sample has left out stays within it (src/render/integrator.hpp); 0 traces every branch to "
          "max_depth. One thread, median of the frames; error in linear radiance.\n\n"
       << "| scene | min_weight | seconds/frame | RMSE | max error | pixels over 1/255 | secondary rays | pruned |\n"
       << "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const DepthRow& r : depths)
        md << "| " << r.scene << " | " << (r.min_weight == 0 ? std::string("0") : "1/" + fmt(1.0 / r.min_weight, "%.0f")) << " | "
           << fmt(r.seconds, "%.4f") << " | " << fmt(r.rmse, "%.2e") << " | " << fmt(r.max_error, "%.2e") << " | "
           << fmt(100.0 * r.over_fraction, "%.3f") << " % | " << r.secondary << " | " << r.pruned << " |\n";
    write_file(dir / "README.md", md.str());
    std::printf("lanecast accuracy: wrote %s (README.md, kernels.csv, images.csv, plots) in %.1f s\n", dir.string().c_str(),
                total_seconds);
    return 0;
}

}  // namespace lanecast
