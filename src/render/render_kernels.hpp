// SPDX-License-Identifier: Apache-2.0
// src/render/render_kernels.hpp — the SIMD backend's entry points of one target: the tile
// renderer, the stream tracers and `lanecast trace`, at the target's packet width.
//
// src/render/render_kernels.cpp is a per-target source (CMakeLists.txt, LANECAST_TARGET_SOURCES):
// compiled once for the baseline (x86-64-v3, 8 lanes) into lanecast::avx2, and once for
// x86-64-v4 (16 lanes) into lanecast::avx512. Every other source calls the SIMD backend through
// simd_render_kernels(), which returns the table of the process's instruction set
// (src/platform/cpu.hpp, active_isa): no baseline code calls an AVX-512 function directly, and no
// AVX-512 code is reachable on a CPU without it. Each entry computes exactly what the scalar
// backend does (pixels, hits and checksums are bit-identical at every width).
#pragma once

#include "src/platform/cpu.hpp"
#include "src/render/render_tile.hpp"
#include "src/render/trace.hpp"
#include "src/render/trace_workload.hpp"

namespace lanecast {

struct RenderKernels {
    platform::Isa isa;
    // render_tile() for Backend::simd.
    void (*render_tile)(const CompiledScene&, const RenderView&, const Tile&, const PixelTarget&, TileScratch&,
                        RayCounts&);
    // trace_closest / trace_occluded at the target's packet width.
    void (*trace_closest)(const CompiledScene&, const RaySoA&, HitSoA&, Traversal) noexcept;
    void (*trace_occluded)(const CompiledScene&, const RaySoA&, AlignedVector<std::int32_t>&, Traversal) noexcept;
    // trace_workload() for Backend::simd.
    TraceResult (*trace_workload)(const CompiledScene&, const TraceOptions&);
};

namespace avx2 {
const RenderKernels& render_kernels() noexcept;
}
namespace avx512 {
const RenderKernels& render_kernels() noexcept;  // only where platform::isa_compiled(Isa::avx512)
}

// The table of `isa` (avx512 or avx2; scalar has none: the caller runs the scalar backend).
const RenderKernels& render_kernels_for(platform::Isa isa) noexcept;
// The table of the process's instruction set, or nullptr where it is scalar.
inline const RenderKernels* simd_render_kernels() noexcept {
    const platform::Isa isa = platform::active_isa();
    return isa == platform::Isa::scalar ? nullptr : &render_kernels_for(isa);
}

}  // namespace lanecast
