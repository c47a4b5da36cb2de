// SPDX-License-Identifier: Apache-2.0
// Mishra and Deb 2017 score the stability of each consecutive pair of an assembly sequence from
// a matrix the designer fills in; this fills it from the geometry. A departure from a static
// criterion per partial assembly (is every part held by the parts below it?): the product model
// scores consecutive pairs (the stability index SI sums SM[s_k][s_k+1]), so support is scored for
// the part put in right after its support.
#include "cad/support_stability.hpp"

namespace asmplan {

IntMatrix support_stability(const std::map<Direction, IntMatrix>& removal, const IntMatrix& contact,
                            const std::vector<std::pair<int, int>>& fastened) {
    const std::size_t n = contact.size();
    IntMatrix out(n, std::vector<int>(n, 0));
    const auto down = removal.find(Direction::MinusZ);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            if (i == j || !contact[i][j]) continue;
            const bool rests = down != removal.end() && down->second[j][i] == 1;
            out[i][j] = rests ? 2 : 1;
        }
    for (const auto& [holder, held] : fastened)
        if (holder != held) out[static_cast<std::size_t>(holder)][static_cast<std::size_t>(held)] = 2;
    return out;
}

}  // namespace asmplan
