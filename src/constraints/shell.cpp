// SPDX-License-Identifier: Apache-2.0
#include "constraints/shell.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "constraints/relation_matrix.hpp"
#include "constraints/subassembly_identification.hpp"

namespace asmplan {

std::string_view to_string(ShellRole role) {
    switch (role) {
        case ShellRole::Foundation: return "foundation";
        case ShellRole::Axial: return "axial";
        case ShellRole::Radial: return "radial";
    }
    return "";
}

void compile_shell(const Product& product, Problem& pb) {
    const ShellModel& shell = *product.shell;
    const int n = pb.n;
    const auto un = static_cast<std::size_t>(n);
    int foundation = shell.foundation - 1;
    if (pb.subassemblies.empty()) {
        const SubassemblyIdentification found = identify_subassemblies(product);
        pb.subassemblies = found.subassemblies;
        pb.subassemblies_identified = true;
        foundation = found.foundation - 1;
    } else if (foundation < 0) {
        foundation = choose_foundation(product) - 1;
    }
    std::vector<int> group(un, -1);
    pb.shell_role.assign(un, ShellRole::Axial);
    for (std::size_t s = 0; s < pb.subassemblies.size(); ++s)
        for (int id : pb.subassemblies[s].parts) {
            group[static_cast<std::size_t>(id - 1)] = static_cast<int>(s);
            if (pb.subassemblies[s].kind == SubassemblyKind::Radial)
                pb.shell_role[static_cast<std::size_t>(id - 1)] = ShellRole::Radial;
        }
    pb.shell_role[static_cast<std::size_t>(foundation)] = ShellRole::Foundation;
    pb.base = foundation;

    const std::uint8_t plus = direction_bit(Direction::PlusY), minus = direction_bit(Direction::MinusY);
    for (std::size_t i = 0; i < un; ++i) {
        const std::uint8_t given = product.parts[i].directions.empty() ? all_directions_mask : pb.direction_mask[i];
        pb.direction_mask[i] = static_cast<std::uint8_t>(given & (plus | minus));
    }
    const IntMatrix& a = shell.interference_y;
    auto same_group = [&](std::size_t i, std::size_t j) { return i == j || (group[i] >= 0 && group[i] == group[j]); };
    auto related = [&](std::size_t i, std::size_t j) {
        if (a[i][j] || a[j][i]) return true;
        return !product.contact.empty() && (product.contact[i][j] || product.contact[j][i]);
    };
    pb.has_interference = true;
    auto& open_plus = pb.blockers[static_cast<std::size_t>(Direction::PlusY)];
    auto& open_minus = pb.blockers[static_cast<std::size_t>(Direction::MinusY)];
    for (std::size_t e = 0; e < un; ++e) {
        if (pb.shell_role[e] == ShellRole::Foundation) continue;
        pb.predecessors[e].insert(foundation);
        for (std::size_t p = 0; p < un; ++p) {
            if (same_group(e, p)) continue;
            const int q = static_cast<int>(p);
            if (pb.shell_role[e] == ShellRole::Axial) {
                if (a[e][p]) open_plus[e].insert(q);
                if (a[p][e]) open_minus[e].insert(q);
                if (pb.shell_role[p] == ShellRole::Radial && related(e, p)) pb.predecessors[e].insert(q);
            } else if (pb.shell_role[p] == ShellRole::Radial) {
                if (a[e][p]) {
                    open_plus[e].insert(q);
                    open_minus[e].insert(q);
                }
                if (a[p][e] && shell.component_codes[p] < shell.component_codes[e]) open_minus[e].insert(q);
            }
        }
    }
    if (!shell.relation_matrix.empty()) {
        pb.relation = shell.relation_matrix;
    } else {
        // Figure 4 gives the foundation the radial style in l; built matrices follow it.
        std::vector<bool> radial(un);
        for (std::size_t i = 0; i < un; ++i) radial[i] = pb.shell_role[i] != ShellRole::Axial;
        pb.relation = build_relation_matrix(shell, radial);
    }
}

std::string shell_direction_notation(const Problem& pb, int part_index, std::uint8_t directions, bool first_step) {
    const ShellRole role = pb.shell_role[static_cast<std::size_t>(part_index)];
    if (role == ShellRole::Foundation && first_step) return "Basic";
    const bool plus = directions & direction_bit(Direction::PlusY);
    const bool minus = directions & direction_bit(Direction::MinusY);
    std::string sign = plus && minus ? "±" : plus ? "+" : minus ? "-" : "none";
    if (sign == "none") return "none";
    return sign + (role == ShellRole::Radial ? "YRa" : "Y");
}

std::string explain_blocked(const Problem& pb, int part_index, const PartSet& assembled) {
    const auto i = static_cast<std::size_t>(part_index);
    auto ids = [&](const PartSet& m) {
        std::vector<int> out;
        m.for_each([&](int p) { out.push_back(p + 1); });
        return fmt::format("{}", fmt::join(out, ", "));
    };
    std::vector<std::string> reasons;
    if (const PartSet missing = pb.predecessors[i] - assembled; !missing.none())
        reasons.push_back("needs " + ids(missing) + " first");
    for (Direction d : {Direction::PlusY, Direction::MinusY}) {
        if (!(pb.direction_mask[i] & direction_bit(d))) continue;
        if (const PartSet by = pb.blockers[static_cast<std::size_t>(d)][i] & assembled; !by.none())
            reasons.push_back(fmt::format("{} closed by {}", d == Direction::PlusY ? "+Y" : "-Y", ids(by)));
    }
    return fmt::format("{}", fmt::join(reasons, "; "));
}

}  // namespace asmplan
