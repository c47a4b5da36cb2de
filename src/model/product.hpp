// SPDX-License-Identifier: Apache-2.0
// The product model: parts, their candidate tools and directions, and the relation matrices.
//
// Parts are numbered 1..n as in the papers. Matrices are indexed [i-1][j-1]. PM[i][j] = 1 means
// part j must be assembled before part i (row = the part, columns = its predecessors), as in
// Mishra and Deb 2017 Figure 7 and Lakshman and Yatindra 2017 Tables 1-2.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "model/direction.hpp"

namespace asmplan {

using IntMatrix = std::vector<std::vector<int>>;
using RealMatrix = std::vector<std::vector<double>>;

enum class PartType { Functional, Fastener };

std::string_view to_string(PartType t);

/// The attributes resource selection reads (Lakshman and Yatindra 2017 CLIPS templates; Mishra and Deb 2017's database).
/// Every one is optional: a product for sequencing alone needs none of them.
struct PartAttributes {
    std::optional<double> mass;                               ///< kg
    std::optional<std::string> shape;                         ///< cuboidal, cylindrical, spherical, disc_shaped, flat, others
    std::optional<double> length, breadth, height, diameter;  ///< mm
    std::optional<std::string> fastener_type;                 ///< screw, bolt, nut, rivet, ...
    std::optional<std::string> specification;                 ///< e.g. M5
    std::optional<std::string> head_type;                     ///< slotted, hexagonal, phillips, ...
    std::optional<double> head_size_1, head_size_2;           ///< mm
    bool empty() const {
        return !mass && !shape && !length && !breadth && !height && !diameter && !fastener_type && !specification &&
               !head_type && !head_size_1 && !head_size_2;
    }
};

/// The most parts a product may have (its matrices are n x n: 4,096 parts take 64 MB per
/// matrix), the most identical items one part may stand for, and the most distinct candidate
/// tools of a product (a part's tools are one 64-bit mask, constraints/problem.hpp); all are
/// checked before anything is allocated.
inline constexpr int max_supported_parts = 4096;
inline constexpr int max_part_count = 10000;
inline constexpr int max_distinct_tools = 64;
/// The most sequences a run may be asked to rank (--best K), and a plan file may hold.
inline constexpr int max_best_count = 1000;

struct Part {
    int id = 0;
    std::string name;
    PartType type = PartType::Functional;
    int count = 1;      ///< a "bolt set" of 4 is one part with count 4
    bool base = false;  ///< the base (foundation) component the assembly starts from
    /// Candidate tools or grippers; empty means "no tool data": the part then never causes a
    /// tool change.
    std::vector<std::string> tools;
    /// Candidate assembly directions; empty means any of the six.
    std::vector<Direction> directions;
    std::string operation = "insert";  // operation type (insert, screw, rivet, press, ...)
    PartAttributes attributes;
    /// Where each item of the part is mounted: its grasp point in the assembly frame (x, y, z mm,
    /// the frame the fixture holds, the base's grasp point at its origin), one per item, so a
    /// bolt set of 4 has four. Empty: every item at the origin (the papers give no geometry).
    std::vector<std::array<double, 3>> mounting;
};

/// Song et al. 2014 section 2: axial subassemblies go in along the shaft axis directly; radial ones
/// are moved radially inside the shell before they go in along the axis.
enum class SubassemblyKind { Unspecified, Axial, Radial };

std::string_view to_string(SubassemblyKind k);

struct Subassembly {
    std::string name;
    std::vector<int> parts;  ///< 1-based part ids
    SubassemblyKind kind = SubassemblyKind::Unspecified;
};

/// One cell r_ij = (a_ij, l_ij, n_ij) of the assembly relation matrix of Song et al. 2014 section 3.1.
struct RelationCell {
    int a = 0;  ///< 1: part i, moved along +Y, collides with part j
    int l = 0;  ///< subassembly style of (i, j), Table 1: Sa-Sa -2, Sa-Sr -1, Sr-Sa 1, Sr-Sr 2
    int n = 0;  ///< component codes: -1 code(i) < code(j), 1 greater, 0 equal
    bool operator==(const RelationCell&) const = default;
};

using RelationMatrix = std::vector<std::vector<RelationCell>>;

/// A product whose parts go into an enclosed shell along one axis (Song et al. 2014). Directions are
/// the two senses of the shaft axis, Y; the radial moves (written ±YRa) happen inside the shell.
struct ShellModel {
    int foundation = 0;                ///< 1-based id of the shell (the foundation part)
    std::vector<int> component_codes;  ///< per part; larger = farther from the assembly hole
    /// a_ij of every pair, either given directly or taken from the relation matrix.
    IntMatrix interference_y;
    /// The relation matrix as given (Figure 4); empty when built from the model.
    RelationMatrix relation_matrix;
    /// The direction a radial part moves in along X, through the shell's side, before it moves
    /// along Y: the paper's R_a combines ±Y with ±X but never says which sign, so the product
    /// says it (+x unless given).
    Direction radial_direction = Direction::PlusX;
};

struct Product {
    std::string name;
    std::string description;
    std::vector<Part> parts;
    IntMatrix precedence;  ///< n x n, 0/1
    IntMatrix stability;   ///< n x n, 0..3 (0/1/2 in Mishra and Deb 2017, 1/2/3 in Murali et al. 2018)
    IntMatrix contact;     ///< n x n, 0/1 liaison matrix; may be empty
    /// I_d[i][j] = 1 when part i, moved along d, collides with part j (Murali et al. 2018, Lakshman and Yatindra 2017 ACO).
    std::map<Direction, IntMatrix> interference;
    std::optional<RealMatrix> transition_cost;  ///< e.g. robot travel between part i and part j
    std::vector<Subassembly> subassemblies;     ///< preferred groupings (Song et al. 2014)
    std::optional<ShellModel> shell;            ///< set for enclosed-shell products (Song et al. 2014)
    nlohmann::json provenance = nlohmann::json::object();
    std::string source;  ///< file the product was read from, for messages

    int size() const { return static_cast<int>(parts.size()); }
    const Part& part(int id) const { return parts.at(static_cast<std::size_t>(id - 1)); }
};

}  // namespace asmplan
