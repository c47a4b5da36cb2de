// SPDX-License-Identifier: Apache-2.0
#include "robot/yaskawa_type.hpp"

#include <fmt/format.h>

#include <cmath>

namespace asmplan {

namespace {

// q in (-360, 360], as the manual's ranges are written.
double within_turn(double q) {
    q = std::fmod(q, 720.0);
    if (q > 360) q -= 720;
    if (q <= -360) q += 720;
    return q;
}

}  // namespace

YaskawaType yaskawa_type(const RobotArm& arm, const JointAngles& q) {
    YaskawaType t;
    const double r = within_turn(q[3]);
    const bool flip = (r > -90 && r <= 90) || r > 270 || r <= -270;
    t.no_flip = flip ? 0 : 1;
    t.r_over_180 = std::abs(q[3]) >= 180 ? 1 : 0;
    t.t_over_180 = std::abs(q[5]) >= 180 ? 1 : 0;
    t.s_over_180 = std::abs(q[0]) >= 180 ? 1 : 0;
    const auto frames = joint_frames(arm, q);
    const auto& l = frames[1].p;
    const auto& u = frames[2].p;
    const auto& wrist = frames[4].p;
    // The arm's vertical plane: its x is the S axis turned by S, horizontal.
    const double s = q[0] * std::acos(-1.0) / 180;
    const double ax = std::cos(s), ay = std::sin(s);
    auto ahead = [&](const std::array<double, 3>& p) { return p[0] * ax + p[1] * ay; };
    t.rear = ahead(wrist) < ahead(frames[0].p) ? 1 : 0;
    const double lh = ahead(l), uh = ahead(u), wh = ahead(wrist);
    if (std::abs(wh - lh) > 1e-9) {
        const double line_z = l[2] + (wrist[2] - l[2]) * (uh - lh) / (wh - lh);
        t.lower_arm = u[2] < line_z ? 1 : 0;
    } else {
        // The wrist straight above or below the shoulder: the elbow is "up" on the side it bends to.
        t.lower_arm = (uh - lh) * (wrist[2] - l[2]) > 0 ? 1 : 0;
    }
    return t;
}

std::string rconf_fields(const YaskawaType& t) {
    const std::array<int, 6> f = t.flags();
    std::string s = fmt::format("{},{},{},{},{},{}", f[0], f[1], f[2], f[3], f[4], f[5]);
    for (int k = 6; k < rconf_field_count; ++k) s += ",0";
    return s;
}

}  // namespace asmplan
