// SPDX-License-Identifier: Apache-2.0
// tests/test_lanes.cpp — the lane vocabulary of soa/lanes.hpp: every operation a kernel relies on
// gives the same bits in the scalar float instantiation and in each lane of every packet type of
// the TU's target (floatv; floatv16 in lanecast_tests_avx512): min/max with NaN and signed zeros, select,
// fma's single rounding, negation's signed zero, sqrt, abs, copysign, is_finite; plus the mask
// helpers (any/all/none/count/bits, mask_not, mask_eq), gathers and index lanes, blocked tables'
// slots (soa/blocks.hpp), and the exact bit-level helpers split_exponent / pow2_int / round_even.
#include "soa/blocks.hpp"
#include "soa/lanes.hpp"
#include "src/platform/cpu.hpp"
#include "tests/oracle.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace lanecast;
using namespace lanecast::test;
using simd::floatv;

namespace {

// Values where std::min/max, minps/maxps and naive code disagree.
const std::vector<float>& edge_values() {
    static const std::vector<float> v{0.0f, -0.0f, 1.0f, -1.0f, kInf, -kInf, kNaN, -kNaN,
                                      std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::max()};
    return v;
}

// Same bits, or both NaN. Which NaN an arithmetic operation returns when both operands are NaN
// (x86 keeps the first operand's) is not part of the contract: the compiler may commute a + b and
// a * b. Selects, min and max move operands and are compared strictly.
bool same_value(float a, float b) { return same_bits(a, b) || (std::isnan(a) && std::isnan(b)); }

// Applies a binary op to all pairs of values: lanes of every packet type against the float oracle.
template <class P, class Op>
std::size_t count_binary_mismatches_at(const std::vector<float>& values, Op&& op, bool strict) {
    constexpr std::size_t w = simd::width_v<P>;
    std::size_t bad = 0;
    for (const float a : values) {
        alignas(64) std::array<float, w> bs{};
        for (std::size_t start = 0; start < values.size(); start += w) {
            for (std::size_t k = 0; k < w; ++k) bs[k] = values[(start + k) % values.size()];
            const P r = op(P(a), P::load_aligned(bs.data()));
            for (std::size_t k = 0; k < w; ++k) {
                const float expect = op(a, bs[k]);
                bad += strict ? !same_bits(r.get(k), expect) : !same_value(r.get(k), expect);
            }
        }
    }
    return bad;
}
template <class Op>
std::size_t count_binary_mismatches(const std::vector<float>& values, Op&& op, bool strict = false) {
    std::size_t bad = 0;
    for_each_packet_type([&](auto packet) {
        bad += count_binary_mismatches_at<typename decltype(packet)::type>(values, op, strict);
    });
    return bad;
}

}  // namespace

TEST_CASE("simd::min/max: std semantics for NaN and signed zeros, equal in float and every packet type") {
    // std::min(a, b) = (b < a) ? b : a, std::max(a, b) = (a < b) ? b : a.
    for (const float a : edge_values())
        for (const float b : edge_values()) {
            CHECK(same_bits(simd::min(a, b), std::min(a, b)));
            CHECK(same_bits(simd::max(a, b), std::max(a, b)));
        }
    CHECK(count_binary_mismatches(edge_values(), [](const auto& a, const auto& b) { return simd::min(a, b); }, true) == 0);
    CHECK(count_binary_mismatches(edge_values(), [](const auto& a, const auto& b) { return simd::max(a, b); }, true) == 0);
    // The first operand wins ties and NaN in the second position.
    CHECK(same_bits(simd::min(0.0f, -0.0f), 0.0f));
    CHECK(same_bits(simd::min(-0.0f, 0.0f), -0.0f));
    CHECK(simd::max(1.0f, kNaN) == 1.0f);
    CHECK(std::isnan(simd::max(kNaN, 1.0f)));
}

TEST_CASE("simd::fma and friends: exactly rounded, equal in float and every packet type") {
    // fma rounds once: (1 + 2^-23)^2 - (1 + 2^-22) = 2^-46 exactly; a separate multiply gives 0.
    const float a = 1.0f + 0x1p-23f, c = -(1.0f + 0x1p-22f);
    CHECK(simd::fma(a, a, c) == 0x1p-46f);
    CHECK(simd::fma(floatv(a), floatv(a), floatv(c)).get(3) == 0x1p-46f);
    std::vector<float> values = edge_values();
    Rng rng(51);
    INFO("seed = 51");
    for (int i = 0; i < 200; ++i) values.push_back(rng.uniform(-4.0f, 4.0f) * rng.decades(-10.0f, 10.0f));
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto& y) { return simd::fma(x, y, x); }) == 0);
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto& y) { return x / y; }) == 0);
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto& y) { return simd::sqrt(x * y); }) == 0);
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto& y) { return simd::copysign(x, y); }) == 0);
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto& y) { return simd::abs(x) - y; }) == 0);
    // -(+0) is -0 (a sign-bit flip, not 0 - x), strictly for simd::neg: the edge values hold both zeros.
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto& y) { return simd::neg(x * y); }) == 0);
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto&) { return simd::neg(x); }, true) == 0);
    CHECK(count_binary_mismatches(values, [](const auto& x, const auto& y) {
              return simd::select(simd::is_finite(x * y), x, y);
          }, true) == 0);
}

// simd::neg is the one negation kernels use: a sign-bit flip in every lane type, so a signed zero
// that reaches a division or a returned t has the scalar kernel's sign in every instantiation.
template <class P>
void check_negated_zeros() {
    const P pz(0.0f), nz(-0.0f);
    for (std::size_t k = 0; k < simd::width_v<P>; ++k) {
        const float neg_pz = simd::get(simd::neg(pz), k), neg_nz = simd::get(simd::neg(nz), k);
        CHECK(same_bits(neg_pz, simd::neg(0.0f)));
        CHECK(same_bits(neg_pz, -0.0f));
        CHECK(same_bits(neg_nz, simd::neg(-0.0f)));
        CHECK(same_bits(neg_nz, 0.0f));
    }
}

TEST_CASE("simd::neg: -(+0) is -0 and -(-0) is +0, bit for bit in float and every packet type") {
    CHECK(same_bits(simd::neg(0.0f), -0.0f));
    CHECK(same_bits(simd::neg(-0.0f), 0.0f));
    CHECK(std::signbit(simd::neg(0.0)));
    check_negated_zeros<floatv>();
#if LANECAST_HAS_LANES16
    check_negated_zeros<simd::floatv16>();
#endif
    for_each_packet_type([](auto packet) { check_negated_zeros<typename decltype(packet)::type>(); });
    // Vec3's unary minus negates each component with simd::neg.
    const Vec3<floatv> v = -Vec3<floatv>(floatv(0.0f), floatv(-0.0f), floatv(1.0f));
    CHECK(same_bits(v.x.get(7), -0.0f));
    CHECK(same_bits(v.y.get(0), 0.0f));
    CHECK(v.z.get(3) == -1.0f);
}

TEST_CASE("simd::is_finite: false exactly for NaN and +-Inf") {
    for (const float x : edge_values()) {
        CHECK(simd::is_finite(x) == std::isfinite(x));
        CHECK(simd::get(simd::is_finite(floatv(x)), 5) == std::isfinite(x));
    }
}

TEST_CASE_TEMPLATE("simd::select, any/all/none, count, bits, mask_not, mask_eq: per-lane masks", P, LANECAST_TEST_PACKET_TYPES) {
    constexpr std::size_t w = simd::width_v<P>;
    const P seq = simd::lane_sequence<P>();
    const auto m = seq < P(3.0f);  // lanes 0, 1, 2
    CHECK(simd::count(m) == 3);
    CHECK(simd::bits(m) == 0b111u);
    CHECK(simd::any(m));
    CHECK(!simd::all(m));
    CHECK(!simd::none(m));
    CHECK(simd::none(seq < P(0.0f)));
    CHECK(simd::all(seq < P(float(w))));
    CHECK(simd::bits(seq >= P(float(w - 1))) == 1u << (w - 1));
    CHECK(simd::count(simd::mask_of<P>(true)) == int(w));
    const P s = simd::select(m, P(1.0f), P(-1.0f));
    for (std::size_t k = 0; k < w; ++k) CHECK(s.get(k) == (k < 3 ? 1.0f : -1.0f));
    // Index lanes follow a float mask of the same width.
    const simd::index_t<P> picked = simd::select(m, simd::index_of<P>(7), simd::index_of<P>(-1));
    for (std::size_t k = 0; k < w; ++k) CHECK(picked.get(k) == (k < 3 ? 7 : -1));
    CHECK(simd::count(true) == 1);
    CHECK(simd::bits(false) == 0u);
    CHECK(simd::select(true, 2.0f, 3.0f) == 2.0f);
    CHECK(simd::get(simd::mask_of<P>(true), 6));
    // Complement and equality, lane by lane (every lane set, then every lane checked).
    const auto from2 = seq >= P(2.0f), from5 = seq >= P(5.0f);
    const unsigned all_lanes = w == 32 ? ~0u : (1u << w) - 1u;
    CHECK(simd::bits(simd::mask_not(m)) == (all_lanes & ~0b111u));
    CHECK(simd::bits(simd::mask_not(simd::mask_of<P>(false))) == all_lanes);
    for (std::size_t k = 0; k < w; ++k) {
        INFO("lane " << k);
        CHECK(simd::get(simd::mask_eq(m, from2), k) == ((k < 3) == (k >= 2)));  // true only in lane 2
        CHECK(simd::get(simd::mask_eq(m, from5), k) == ((k < 3) == (k >= 5)));  // true in lanes 3, 4
    }
    CHECK(simd::mask_not(false));
    CHECK(simd::mask_eq(true, true));
    CHECK(!simd::mask_eq(true, false));
}

TEST_CASE_TEMPLATE("simd::gather and index lanes: lane k reads base[index[k]]", P, LANECAST_TEST_PACKET_TYPES) {
    constexpr std::size_t w = simd::width_v<P>;
    AlignedVector<float> base(64);
    for (std::size_t i = 0; i < base.size(); ++i) base[i] = static_cast<float>(i) * 0.5f - 3.0f;
    const std::int32_t pattern[16] = {63, 0, 5, 5, 17, 1, 40, 2, 9, 62, 33, 8, 8, 21, 60, 3};
    alignas(64) std::int32_t idx[w] = {};
    for (std::size_t k = 0; k < w; ++k) idx[k] = pattern[k % 16];  // 32 lanes in floatv16_pair
    const simd::index_t<P> iv = simd::load_index<P>(idx);
    const P g = simd::gather<P>(base.data(), iv);
    for (std::size_t k = 0; k < w; ++k) {
        CHECK(same_bits(g.get(k), base[static_cast<std::size_t>(idx[k])]));
        CHECK(same_bits(g.get(k), simd::gather<float>(base.data(), idx[k])));
    }
    alignas(64) std::int32_t back[w] = {};
    simd::store_index<P>(back, iv);
    for (std::size_t k = 0; k < w; ++k) CHECK(back[k] == idx[k]);
    // Integral float lanes as index lanes (truncation, as the scalar cast).
    const simd::index_t<P> from = simd::index_from_float<P>(simd::lane_sequence<P>() * P(3.0f));
    for (std::size_t k = 0; k < w; ++k) CHECK(from.get(k) == int(3 * k));
}

// A blocked table (soa/blocks.hpp) of 3 fields over 40 primitives, in blocks of 16.
enum class TestField : std::uint8_t { a, b, c, count };

TEST_CASE_TEMPLATE("FieldBlocks: at, field_broadcast and gather_field address the same slot", P, LANECAST_TEST_PACKET_TYPES) {
    constexpr std::size_t w = simd::width_v<P>;
    FieldBlocks<TestField> t;
    t.resize(40);
    CHECK(t.data.size() == padded_size(40) / kBlockWidth * (kBlockWidth * 3));  // 3 or 4 blocks (kPadWidth 16 or 32)
    for (std::size_t i = 0; i < 40; ++i)
        for (std::size_t f = 0; f < 3; ++f) t.at(static_cast<TestField>(f), i) = static_cast<float>(100 * f + i);
    // The slots never overlap: every value written is read back.
    for (std::size_t i = 0; i < 40; ++i) {
        CHECK(t.at(TestField::c, i) == static_cast<float>(200 + i));
        CHECK(field_broadcast<float>(t.field_base(i), TestField::b) == static_cast<float>(100 + i));
        CHECK(same_bits(field_broadcast<P>(t.field_base(i), TestField::a).get(w - 1), static_cast<float>(i)));
    }
    // Indices across block boundaries (15, 16, 31, 32, 39), as one lane each.
    const std::int32_t pattern[16] = {15, 16, 0, 39, 31, 32, 1, 17, 33, 14, 2, 30, 38, 18, 5, 20};
    alignas(64) std::int32_t idx[w] = {};
    for (std::size_t k = 0; k < w; ++k) idx[k] = pattern[k % 16];
    const simd::index_t<P> iv = simd::load_index<P>(idx);
    for (std::size_t f = 0; f < 3; ++f) {
        const P g = gather_field<P>(t, static_cast<TestField>(f), iv);
        for (std::size_t k = 0; k < w; ++k) {
            CHECK(same_bits(g.get(k), static_cast<float>(100 * f + static_cast<std::size_t>(idx[k]))));
            CHECK(same_bits(g.get(k), gather_field<float>(t, static_cast<TestField>(f), idx[k])));
        }
    }
}

TEST_CASE("simd::TableGather and IndexSpill: equal to gather for every table size") {
    // Table sizes on both sides of the vpermps paths (<= 8, <= 16) and the spill path (> 16).
    Rng rng(53);
    INFO("seed = 53");
    for (const std::size_t count : {1u, 3u, 8u, 9u, 13u, 16u, 17u, 40u}) {
        INFO("count = " << count);
        AlignedVector<float> column(padded_size(count), -7.0f);
        for (std::size_t i = 0; i < count; ++i) column[i] = rng.uniform(-1.0f, 1.0f) * rng.decades(-20.0f, 20.0f);
        std::size_t bad = 0;
        for (int trial = 0; trial < 200; ++trial) {
            alignas(32) std::int32_t idx[simd::kWidth];
            for (auto& i : idx) i = static_cast<std::int32_t>(rng.below(static_cast<std::uint32_t>(count)));
            const simd::intv iv = simd::load_index<floatv>(idx);
            const floatv t = simd::TableGather<floatv>(iv, count)(column.data());
            const floatv g = simd::gather<floatv>(column.data(), iv);
            const floatv s = simd::gather<floatv>(column.data(), simd::spill_index<floatv>(iv));
            for (std::size_t k = 0; k < simd::kWidth; ++k) {
                const float expect = simd::TableGather<float>(idx[k], count)(column.data());
                bad += !same_bits(t.get(k), expect) || !same_bits(g.get(k), expect) || !same_bits(s.get(k), expect) ||
                       !same_bits(expect, column[static_cast<std::size_t>(idx[k])]);
            }
        }
        CHECK(bad == 0);
    }
}

#if LANECAST_HAS_LANES16
TEST_CASE("simd::TableGather at 16 lanes: equal to gather and to the scalar load for every table size") {
    // Both sides of the vpermps (<= 16) and vpermt2ps (<= 32) paths and the gather beyond.
    Rng rng(54);
    INFO("seed = 54");
    for (const std::size_t count : {1u, 7u, 16u, 17u, 31u, 32u, 33u, 70u}) {
        INFO("count = " << count);
        AlignedVector<float> column(padded_size(count), -7.0f);
        for (std::size_t i = 0; i < count; ++i) column[i] = rng.uniform(-1.0f, 1.0f) * rng.decades(-20.0f, 20.0f);
        std::size_t bad = 0;
        for (int trial = 0; trial < 200; ++trial) {
            alignas(64) std::int32_t idx[simd::floatv16::size];
            for (auto& i : idx) i = static_cast<std::int32_t>(rng.below(static_cast<std::uint32_t>(count)));
            const simd::intv16 iv = simd::load_index<simd::floatv16>(idx);
            const simd::floatv16 t = simd::TableGather<simd::floatv16>(iv, count)(column.data());
            const simd::floatv16 g = simd::gather<simd::floatv16>(column.data(), iv);
            for (std::size_t k = 0; k < simd::floatv16::size; ++k)
                bad += !same_bits(t.get(k), column[static_cast<std::size_t>(idx[k])]) ||
                       !same_bits(g.get(k), column[static_cast<std::size_t>(idx[k])]);
        }
        CHECK(bad == 0);
    }
}
#endif

TEST_CASE_TEMPLATE("simd::split_exponent / pow2_int / round_even: exact, equal in float and every packet type", P,
                   LANECAST_TEST_PACKET_TYPES) {
    Rng rng(52);
    INFO("seed = 52");
    std::size_t bad = 0, bad_lanes = 0;
    for (int i = 0; i < 20'000; ++i) {
        // Normal positive floats over the whole exponent range.
        const float x = std::ldexp(1.0f + rng.uniform(), static_cast<int>(rng.below(252)) - 126);
        float m = 0;
        const float e = simd::split_exponent(x, m);
        bad += !(m >= 1.0f && m < 2.0f && e == std::floor(e) && m * simd::pow2_int(e) == x);
        P mv;
        const P ev = simd::split_exponent(P(x), mv);
        bad_lanes += !(same_bits(mv.get(2), m) && same_bits(ev.get(2), e));
        const P p2 = simd::pow2_int(ev);
        bad_lanes += !same_bits(p2.get(simd::width_v<P> - 1), simd::pow2_int(e));
    }
    CHECK(bad == 0);
    CHECK(bad_lanes == 0);
    // The ends of the exponent range.
    CHECK(simd::pow2_int(-126.0f) == std::numeric_limits<float>::min());
    CHECK(simd::pow2_int(127.0f) == 0x1p127f);
    CHECK(simd::pow2_int(0.0) == 1.0);
    double md = 0;
    CHECK(simd::split_exponent(0.75, md) == -1.0);
    CHECK(md == 1.5);
    // round_even: ties to even, signed zero kept, equal in both instantiations.
    const std::vector<float> r{0.5f, 1.5f, 2.5f, -0.5f, -1.5f, -2.5f, 0.49999997f, -0.0f, 3.7f, -3.7f, 8388609.0f};
    const float expect[] = {0.0f, 2.0f, 2.0f, -0.0f, -2.0f, -2.0f, 0.0f, -0.0f, 4.0f, -4.0f, 8388609.0f};
    for (std::size_t i = 0; i < r.size(); ++i) {
        CHECK(same_bits(simd::round_even(r[i]), expect[i]));
        CHECK(same_bits(simd::round_even(P(r[i])).get(1), expect[i]));
    }
}

TEST_CASE("simd::load/store: aligned packets and scalars see the same column") {
    AlignedVector<float> col(padded_size(13));
    for (std::size_t i = 0; i < col.size(); ++i) col[i] = static_cast<float>(i * i);
    const floatv v = simd::load<floatv>(&col[8]);
    for (std::size_t k = 0; k < simd::kWidth; ++k) CHECK(v.get(k) == simd::load<float>(&col[8 + k]));
    AlignedVector<float> out(padded_size(13));
    simd::store<floatv>(&out[8], v);
    simd::store<float>(&out[0], 42.0f);
    CHECK(out[0] == 42.0f);
    CHECK(out[15] == col[15]);
    CHECK(simd::get(simd::lane_sequence<simd::doublev>(), 3) == 3.0);
    CHECK(platform::cpu_supported());
}
