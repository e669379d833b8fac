// SPDX-License-Identifier: Apache-2.0
// tools/accuracy_report/report.hpp — `lanecast accuracy -o DIR`: what each accuracy variant costs in time
// and buys in accuracy, measured, written as Markdown + CSV + gnuplot PNGs.
//
// Kernel level (per kernel and variant, on seeded ray sets uniform / grazing / far / large-scale /
// near-surface (spheres) or edge (triangles)): ns per ray-primitive test (8-wide SIMD, one thread,
// best of 5), the hit/miss disagreement rate against a long double oracle on the same float inputs
// outside a stated silhouette band, median and max relative error of t, and max angular error of
// the normal. Lane precision (float lanes, double lanes, scalar double) is measured here.
// Image level (the showcase and scenes/hard/*.json): seconds per frame (one thread, median of >= 5)
// against the RMSE of the image to the robust-mode render, per accuracy mode or single-knob change.
#pragma once

#include <string>

namespace lanecast {

struct AccuracyReportOptions {
    std::string output_dir;          // created if missing
    std::string source_dir = ".";    // where scenes/ lives
    bool quick = false;              // fewer rays and repeats (smoke test of the command)
    bool plots = true;               // run gnuplot for the PNGs
};

// Runs every measurement and writes DIR/README.md, DIR/kernels.csv, DIR/images.csv,
// DIR/kernel_error_vs_time.png, DIR/image_error_vs_time.png (and the .gp scripts). Returns 0, or
// throws std::runtime_error when an output cannot be written.
int run_accuracy_report(const AccuracyReportOptions& options);

}  // namespace lanecast
