// SPDX-License-Identifier: Apache-2.0
#include "constraints/subassembly_identification.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <set>

namespace asmplan {

namespace {

// Connected groups of `members` under `linked`, each sorted, ordered by smallest id.
template <typename Linked>
std::vector<std::vector<int>> groups_of(const std::vector<int>& members, Linked linked) {
    std::vector<int> root(members.size());
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](int x) {
        while (root[static_cast<std::size_t>(x)] != x) x = root[static_cast<std::size_t>(x)];
        return x;
    };
    for (std::size_t u = 0; u < members.size(); ++u)
        for (std::size_t v = u + 1; v < members.size(); ++v)
            if (linked(members[u], members[v])) root[static_cast<std::size_t>(find(static_cast<int>(u)))] = find(static_cast<int>(v));
    std::vector<std::vector<int>> out;
    std::vector<int> index_of_root(members.size(), -1);
    for (std::size_t u = 0; u < members.size(); ++u) {
        const int r = find(static_cast<int>(u));
        if (index_of_root[static_cast<std::size_t>(r)] < 0) {
            index_of_root[static_cast<std::size_t>(r)] = static_cast<int>(out.size());
            out.emplace_back();
        }
        out[static_cast<std::size_t>(index_of_root[static_cast<std::size_t>(r)])].push_back(members[u] + 1);
    }
    for (auto& g : out) std::sort(g.begin(), g.end());
    std::sort(out.begin(), out.end());
    return out;
}

}  // namespace

int choose_foundation(const Product& product, std::string* rule) {
    const ShellModel& shell = *product.shell;
    auto say = [&](std::string text) {
        if (rule) *rule = std::move(text);
    };
    if (shell.foundation > 0) {
        say("given as the shell's foundation");
        return shell.foundation;
    }
    for (const Part& p : product.parts)
        if (p.base) {
            say("the part marked base");
            return p.id;
        }
    const std::size_t n = product.parts.size();
    int best = 0;
    std::pair<int, int> best_score{-1, -1};
    for (std::size_t i = 0; i < n; ++i) {
        int contacts = 0, interferences = 0;
        for (std::size_t j = 0; j < n; ++j) {
            if (i == j) continue;
            if (!product.contact.empty()) contacts += product.contact[i][j] || product.contact[j][i];
            interferences += shell.interference_y[i][j] || shell.interference_y[j][i];
        }
        const std::pair<int, int> score{contacts, interferences};
        if (score > best_score) {
            best_score = score;
            best = static_cast<int>(i) + 1;
        }
    }
    say(product.contact.empty() ? "the part interfering with the most parts"
                                : "the part in contact with the most parts");
    return best;
}

SubassemblyIdentification identify_subassemblies(const Product& product) {
    const ShellModel& shell = *product.shell;
    const IntMatrix& a = shell.interference_y;
    const std::size_t n = product.parts.size();
    SubassemblyIdentification result;
    result.foundation = choose_foundation(product, &result.foundation_rule);
    const auto b = static_cast<std::size_t>(result.foundation - 1);

    std::vector<bool> radial(n, false);
    auto locked_by = [&](std::size_t p) {
        bool above = false, below = false;
        for (std::size_t q = 0; q < n; ++q) {
            if (q == p || !(q == b || radial[q])) continue;
            above = above || a[p][q];
            below = below || a[q][p];
        }
        return above && below;
    };
    for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t p = 0; p < n; ++p)
            if (p != b && !radial[p] && locked_by(p)) radial[p] = grew = true;
    }
    auto related = [&](int u, int v) {
        const auto i = static_cast<std::size_t>(u), j = static_cast<std::size_t>(v);
        if (!product.contact.empty()) return product.contact[i][j] != 0 || product.contact[j][i] != 0;
        return a[i][j] != 0 || a[j][i] != 0;
    };
    std::vector<int> axial_parts, radial_parts;
    for (std::size_t p = 0; p < n; ++p) {
        if (p == b) continue;
        (radial[p] ? radial_parts : axial_parts).push_back(static_cast<int>(p));
    }
    const auto axial_groups = groups_of(axial_parts, [&](int u, int v) {
        const auto i = static_cast<std::size_t>(u), j = static_cast<std::size_t>(v);
        return related(u, v) && a[i][j] && a[j][i];
    });
    const auto radial_groups = groups_of(radial_parts, related);
    for (std::size_t k = 0; k < axial_groups.size(); ++k)
        result.subassemblies.push_back({fmt::format("S_a{}", k + 1), axial_groups[k], SubassemblyKind::Axial});
    for (std::size_t k = 0; k < radial_groups.size(); ++k)
        result.subassemblies.push_back({fmt::format("S_r{}", k + 1), radial_groups[k], SubassemblyKind::Radial});
    return result;
}

SubassemblyDifference compare_subassemblies(const std::vector<Subassembly>& given, const std::vector<Subassembly>& identified) {
    auto key = [](const Subassembly& s) {
        std::vector<int> parts = s.parts;
        std::sort(parts.begin(), parts.end());
        return std::make_pair(s.kind, parts);
    };
    std::set<std::pair<SubassemblyKind, std::vector<int>>> given_keys, identified_keys;
    for (const auto& s : given) given_keys.insert(key(s));
    for (const auto& s : identified) identified_keys.insert(key(s));
    SubassemblyDifference d;
    for (const auto& s : identified)
        if (!given_keys.count(key(s))) d.only_identified.push_back(s);
    for (const auto& s : given)
        if (!identified_keys.count(key(s))) d.only_given.push_back(s);
    return d;
}

Product with_identified_subassemblies(const Product& product, const SubassemblyIdentification& found) {
    Product identified = product;
    identified.subassemblies = found.subassemblies;
    if (identified.shell) identified.shell->foundation = found.foundation;
    identified.provenance["subassemblies"] =
        fmt::format("identified by `asmplan subassemblies` (Song et al. 2014 section 2) from {}; foundation part {} ({})", product.source,
                    found.foundation, found.foundation_rule);
    return identified;
}

}  // namespace asmplan
