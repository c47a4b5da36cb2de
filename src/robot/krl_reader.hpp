// SPDX-License-Identifier: Apache-2.0
// A reader of the KRL modules asmplan writes, the .src and its .dat read as the pair the
// controller loads, that validates their structure: used by the tests and by
// `asmplan program --check FILE.src`.
//
// Checked in the .src: CR LF line ends; printable ASCII; the &ACCESS/&REL header; DEF NAME( )
// with NAME the file's name (KRL names are not case-sensitive), a letter then letters, digits
// or '_', at most 24; the INI fold line for line as KUKA's template has it, before any motion;
// every line one of the statements asmplan writes (PTP and LIN to a point of the .dat,
// $VEL.CP, BAS(#VEL_PTP), $BASE, $TOOL as $NULLFRAME or a frame, $LOAD.M, $OUT, WAIT SEC, a call,
// a comment) with its values in range (tool frames within 5 m and A, B, C in [-180, 180], load
// masses 0-1000 kg, outputs 1-4096, PTP speed 1-100 %, path speed 0.001-2 m/s); the first
// motion a PTP to an axis point (E6AXIS: the BCO run), LIN only to Cartesian points; every
// call a subprogram defined in the module; every DEF closed by END.
// In the .dat: &ACCESS/&REL, DEFDAT NAME of the module, ENDDAT; every point declared once,
// E6AXIS with A1-A6 within +-360 deg, E6POS with X, Y, Z within 100 m, A, B, C in [-180, 180],
// Status 0-7 and Turn 0-63, both with E1-E6; an FDAT per point (tool 0-16, base 0-32); PDAT and
// LDAT speeds in range; every point the .src moves to declared, and every declared point used.
#pragma once

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace asmplan {

struct KrlPoint {
    bool axis = false;                  // E6AXIS (A1-A6) rather than E6POS (X, Y, Z, A, B, C)
    std::array<double, 6> values{};     // A1..A6, or X, Y, Z, A, B, C
    std::array<double, 6> external{};   // E1..E6
    int status = -1, turn = -1;         // E6POS only
    int tool = 0;                       // its FDAT's TOOL_NO
};

struct KrlModule {
    std::string name;
    int ptp = 0, lin = 0;
    int external_axes = 0;               // the highest E axis any point moves
    // Each $TOOL set, in order: X, Y, Z mm and A, B, C deg from the flange ($NULLFRAME: zeros).
    std::vector<std::array<double, 6>> tools;
    std::set<int> outputs;               // $OUT numbers switched
    std::vector<std::string> subprograms;  // local DEFs after the main one
    std::vector<std::string> calls;        // in order
    std::map<std::string, KrlPoint> points;  // the .dat's points by name (XP1 ...)
    std::vector<std::string> motions;      // the point of every PTP and LIN, in order
};

// Throws ValidationError "SOURCE:LINE: problem" at the first problem found, SOURCE the .src or
// the .dat (`dat_source`).
KrlModule read_krl(const std::string& src, const std::string& source, const std::string& dat, const std::string& dat_source);
// NAME.src and the NAME.dat beside it.
KrlModule read_krl_file(const std::string& path);

}  // namespace asmplan
