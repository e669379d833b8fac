// SPDX-License-Identifier: Apache-2.0
// soa/lanes.hpp — lane types and the lane vocabulary shared by scalar and SIMD code: the one
// header kernels include for it.
//
// A kernel is a template over a lane type V: `float` or `double` (the scalar fallback and the
// oracle, soa/lanes/scalar.hpp), `simd::floatv` (8 x float on xsimd::fma3<xsimd::avx2>) and
// `simd::doublev` (4 x double, soa/lanes/avx2.hpp), in TUs compiled for x86-64-v4
// `simd::floatv16` (16 x float on xsimd::avx512bw, soa/lanes/avx512.hpp), and `simd::Lockstep<V>`
// (two packets of V in lockstep: floatv_pair, floatv16_pair, soa/lanes/pair.hpp) for latency-bound
// kernels. Kernels spell every operation `simd::op(...)`, qualified: with xsimd arguments an
// unqualified select/any/min is ambiguous (ADL also finds xsimd's); and they negate with
// simd::neg(x), never -x, so -(+0) is -0 in every lane type.
//
// Only exactly rounded operations live here (+ - * /, sqrt, fma, compares, select, bit moves),
// so every SIMD lane equals the scalar instantiation bit for bit (-ffp-contract=off). The one
// deliberate exception is `rcp_estimate`, a raw hardware estimate for the named fast modes.
// The soa/lanes/ headers are the only files that include xsimd or <immintrin.h>.
#pragma once

#include "soa/lanes/scalar.hpp"   // traits, scalar vocabulary
#include "soa/lanes/batch.hpp"    // xsimd batches of any ISA
#include "soa/lanes/native.hpp"   // this build's packet types (avx2.hpp, avx512.hpp), kPadWidth
#include "soa/lanes/generic.hpp"  // min, max, mask_eq, is_finite, mask_of, get
#include "soa/lanes/pair.hpp"     // Lockstep<V>
#include "soa/lanes/gather.hpp"   // loads, stores, gathers, index lanes
#include "soa/lanes/widen.hpp"    // float packets in double precision (widen, narrow)
