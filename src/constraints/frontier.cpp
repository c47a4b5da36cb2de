// SPDX-License-Identifier: Apache-2.0
#include "constraints/frontier.hpp"

namespace asmplan {

Frontier::Frontier(const Problem& pb)
    : pb_(&pb), assembled_(pb.empty_set()), ready_(pb.empty_set()), free_(pb.direction_mask) {
    missing_ = pb.predecessor_count;
    for (int p = 0; p < pb.n; ++p) {
        if (missing_[static_cast<std::size_t>(p)] == 0) ready_.insert(p);
        if (free_[static_cast<std::size_t>(p)] == 0) ++stuck_;
    }
}

bool Frontier::leaves_all_free(int p) const {
    const bool p_stuck = free_[static_cast<std::size_t>(p)] == 0;
    if (stuck_ > (p_stuck ? 1 : 0)) return false;
    for (const auto& [part, directions] : pb_->obstructs[static_cast<std::size_t>(p)])
        if (part != p && !assembled_.contains(part) && (free_[static_cast<std::size_t>(part)] & ~directions) == 0 &&
            free_[static_cast<std::size_t>(part)] != 0)
            return false;
    return true;
}

void Frontier::add(int p) {
    const auto pi = static_cast<std::size_t>(p);
    if (assembled_.contains(p)) return;
    assembled_.insert(p);
    ready_.erase(p);
    ++placed_;
    if (free_[pi] == 0) --stuck_;
    for (int s : pb_->successors[pi])
        if (--missing_[static_cast<std::size_t>(s)] == 0 && !assembled_.contains(s)) ready_.insert(s);
    for (const auto& [part, directions] : pb_->obstructs[pi]) {
        std::uint8_t& free = free_[static_cast<std::size_t>(part)];
        if (free == 0) continue;
        free = static_cast<std::uint8_t>(free & ~directions);
        if (free == 0 && !assembled_.contains(part)) ++stuck_;
    }
}

bool is_feasible(const Problem& pb, const std::vector<int>& sequence) {
    if (static_cast<int>(sequence.size()) != pb.n) return false;
    Frontier frontier(pb);
    for (int p : sequence) {
        if (p < 0 || p >= pb.n || !frontier.insertion_directions(p)) return false;
        frontier.add(p);
    }
    return true;
}

}  // namespace asmplan
