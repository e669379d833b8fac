// SPDX-License-Identifier: Apache-2.0
// src/geometry/profile_spline.hpp — POV-Ray's profile splines (linear, quadratic, cubic, Bézier)
// as cubic Bézier segments, shared by the curved prisms (spline_prism_build.cpp) and the spline
// lathes (lathe_spline_build.cpp).
//
// A segment's end points are taken from the input as they are, so that a joint's two sides are
// the same numbers (and round to the same float); its inner controls come from the segment's
// power form A s^3 + B s^2 + C s + D, converted exactly in double (b1 = D + C / 3, b2 = D +
// (2 C + B) / 3; A enters only through the end point). The forms are POV-Ray's: a quadratic
// segment from p1 to p2 starts with tangent (p2 - p0) / 2; a cubic one is Catmull-Rom's through
// p1, p2 with neighbours p0, p3; a straight one has its controls at its thirds.
#pragma once

#include <utility>

namespace lanecast {

enum class ProfileSpline { linear, quadratic, cubic, bezier };

using ProfilePoint = std::pair<double, double>;
struct ProfileBezier {
    ProfilePoint p[4];
};

inline const char* profile_spline_name(ProfileSpline s) noexcept {
    switch (s) {
        case ProfileSpline::linear: return "linear";
        case ProfileSpline::quadratic: return "quadratic";
        case ProfileSpline::cubic: return "cubic";
        case ProfileSpline::bezier: return "bezier";
    }
    return "?";
}

namespace profile_detail {
inline ProfilePoint combo(double wa, const ProfilePoint& a, double wb, const ProfilePoint& b, double wc,
                          const ProfilePoint& c, double wd, const ProfilePoint& d) noexcept {
    return {wa * a.first + wb * b.first + wc * c.first + wd * d.first,
            wa * a.second + wb * b.second + wc * c.second + wd * d.second};
}
inline ProfileBezier from_power(const ProfilePoint& B, const ProfilePoint& C, const ProfilePoint& start,
                                const ProfilePoint& end) noexcept {
    const ProfilePoint& D = start;
    const ProfilePoint b1{D.first + C.first / 3, D.second + C.second / 3};
    const ProfilePoint b2{D.first + (2 * C.first + B.first) / 3, D.second + (2 * C.second + B.second) / 3};
    return {{start, b1, b2, end}};
}
}  // namespace profile_detail

// The straight segment a -> b.
inline ProfileBezier linear_profile_segment(const ProfilePoint& a, const ProfilePoint& b) noexcept {
    const auto at = [&](double s) {
        return ProfilePoint{a.first + (b.first - a.first) * s, a.second + (b.second - a.second) * s};
    };
    return {{a, at(1.0 / 3), at(2.0 / 3), b}};
}
// The quadratic segment p1 -> p2 guided by p0.
inline ProfileBezier quadratic_profile_segment(const ProfilePoint& p0, const ProfilePoint& p1,
                                               const ProfilePoint& p2) noexcept {
    using profile_detail::combo;
    const ProfilePoint B = combo(0.5, p0, -1, p1, 0.5, p2, 0, p2), C = combo(-0.5, p0, 0, p1, 0.5, p2, 0, p2);
    return profile_detail::from_power(B, C, p1, p2);
}
// The Catmull-Rom segment p1 -> p2 with neighbours p0, p3.
inline ProfileBezier cubic_profile_segment(const ProfilePoint& p0, const ProfilePoint& p1, const ProfilePoint& p2,
                                           const ProfilePoint& p3) noexcept {
    using profile_detail::combo;
    const ProfilePoint B = combo(1, p0, -2.5, p1, 2, p2, -0.5, p3), C = combo(-0.5, p0, 0, p1, 0.5, p2, 0, p3);
    return profile_detail::from_power(B, C, p1, p2);
}

}  // namespace lanecast
