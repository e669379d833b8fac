// SPDX-License-Identifier: Apache-2.0
// src/geometry/poly_algebra.hpp — trivariate polynomials in double as exponent -> coefficient
// maps, with sums and products, and their coefficient lists in POV-Ray's poly order: how code
// (tests, benchmarks, the accuracy report) writes a surface as an expression, (r^2 - 1)^2 or
// Barth's sextic, rather than typing its expansion. scenes/generators/implicit_surfaces.py does the
// same for scenes/implicit.json. Compile time only; the kernels never see it.
#pragma once

#include "soa/poly.hpp"

#include <array>
#include <cstddef>
#include <map>
#include <vector>

namespace lanecast {

// POV-Ray's term order for degree n: the index of x^i y^j z^k (i + j + k <= n), -1 if none.
inline int poly_term_index(int degree, int i, int j, int k) noexcept {
    int idx = 0;
    for (int a = degree; a >= 0; --a)
        for (int b = degree - a; b >= 0; --b)
            for (int c = degree - a - b; c >= 0; --c, ++idx)
                if (a == i && b == j && c == k) return idx;
    return -1;
}

struct Poly3 {
    std::map<std::array<int, 3>, double> terms;

    // c x^i y^j z^k.
    static Poly3 term(int i, int j, int k, double c = 1) { return Poly3{{{{i, j, k}, c}}}; }
    static Poly3 constant(double c) { return term(0, 0, 0, c); }

    friend Poly3 operator+(Poly3 a, const Poly3& b) {
        for (const auto& [e, c] : b.terms) a.terms[e] += c;
        return a;
    }
    friend Poly3 operator*(const Poly3& a, double s) {
        Poly3 out = a;
        for (auto& [e, c] : out.terms) c *= s;
        return out;
    }
    friend Poly3 operator-(const Poly3& a, const Poly3& b) { return a + b * -1.0; }
    friend Poly3 operator*(const Poly3& a, const Poly3& b) {
        Poly3 out;
        for (const auto& [ea, ca] : a.terms)
            for (const auto& [eb, cb] : b.terms) out.terms[{ea[0] + eb[0], ea[1] + eb[1], ea[2] + eb[2]}] += ca * cb;
        return out;
    }
    Poly3 pow(int n) const {
        Poly3 out = constant(1);
        for (int k = 0; k < n; ++k) out = out * *this;
        return out;
    }
    int degree() const noexcept {
        int d = 0;
        for (const auto& [e, c] : terms)
            if (c != 0 && e[0] + e[1] + e[2] > d) d = e[0] + e[1] + e[2];
        return d;
    }
    // Every coefficient of total degree <= `degree` (>= degree()) in POV-Ray's order.
    std::vector<double> coefficients(int degree) const {
        std::vector<double> c(static_cast<std::size_t>(poly_term_count(degree)), 0.0);
        for (const auto& [e, v] : terms) {
            const int idx = poly_term_index(degree, e[0], e[1], e[2]);
            if (idx >= 0) c[static_cast<std::size_t>(idx)] += v;
        }
        return c;
    }
};

// x, y, z and x^2 + y^2 + z^2.
inline Poly3 poly_x() { return Poly3::term(1, 0, 0); }
inline Poly3 poly_y() { return Poly3::term(0, 1, 0); }
inline Poly3 poly_z() { return Poly3::term(0, 0, 1); }
inline Poly3 poly_radius2() { return poly_x().pow(2) + poly_y().pow(2) + poly_z().pow(2); }

}  // namespace lanecast
