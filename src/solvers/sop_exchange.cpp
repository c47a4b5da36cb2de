// SPDX-License-Identifier: Apache-2.0
#include "solvers/sop_exchange.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace asmplan {

bool TravelExchange::applies(const Problem& pb) { return pb.has_transition && !pb.has_interference; }

double TravelExchange::asymmetry(const Problem& pb) {
    double difference = 0, total = 0;
    for (int a = 0; a < pb.n; ++a)
        for (int b = a + 1; b < pb.n; ++b) {
            if (pb.predecessors[static_cast<std::size_t>(b)].contains(a) ||
                pb.predecessors[static_cast<std::size_t>(a)].contains(b))
                continue;
            const double ahead = pb.transition[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
            const double back = pb.transition[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)];
            difference += std::abs(ahead - back);
            total += std::abs(ahead) + std::abs(back);
        }
    return total > 0 ? difference / total : 0.0;
}

TravelExchange::TravelExchange(const Problem& pb, int longest, int rescan, bool reversals)
    : n_(pb.n),
      stride_(static_cast<std::size_t>(pb.n) + 2),
      longest_(std::max(1, longest)),
      rescan_(std::max(0, rescan)),
      reversals_(reversals) {
    cost_.assign(stride_ * stride_, 0.0);
    for (int a = 0; a < n_; ++a)
        for (int b = 0; b < n_; ++b)
            cost_[static_cast<std::size_t>(a) * stride_ + static_cast<std::size_t>(b)] =
                pb.transition[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
    const bool whole = std::all_of(cost_.begin(), cost_.end(), [](double c) {
        return std::abs(c) <= double{1 << 28} && c == std::floor(c);
    });
    if (whole)
        for (const double c : cost_) whole_cost_.push_back(static_cast<std::int32_t>(c));
    successors_ = pb.successors;
    successors_.resize(stride_);
    predecessors_.resize(stride_);
    for (int p = 0; p < n_; ++p)
        for (const int later : successors_[static_cast<std::size_t>(p)])
            predecessors_[static_cast<std::size_t>(later)].push_back(p);
    path_.assign(stride_, 0);
    position_.assign(stride_, 0);
    free_until_.assign(stride_, 0);
    latest_predecessor_.assign(stride_, -1);
    mark_.assign(stride_, 0);
    queued_.assign(stride_, 0);
}

double TravelExchange::travel(const std::vector<int>& seq) const {
    double t = 0;
    for (std::size_t k = 1; k < seq.size(); ++k) t += arc(seq[k - 1], seq[k]);
    return t;
}

void TravelExchange::next_epoch() {
    if (++epoch_ == 0) {
        std::fill(mark_.begin(), mark_.end(), 0);
        epoch_ = 1;
    }
}

// A move cuts after path positions h < i < j with j <= n: positions 0 and n + 1 hold the
// sentinels, which never move.
void TravelExchange::to_scan(int first, int last) {
    for (int h = std::max(0, first); h <= std::min(last, n_ - 2); ++h)
        if (!queued_[static_cast<std::size_t>(h)]) {
            queued_[static_cast<std::size_t>(h)] = 1;
            pending_.push_back(h);
        }
}

void TravelExchange::measure_path() {
    if (!reversals_) return;
    const std::size_t size = path_.size();
    forward_.assign(size, 0.0);
    backward_.assign(size, 0.0);
    magnitude_ = 0;
    for (std::size_t p = 1; p < size; ++p) {
        const double ahead = arc(path_[p - 1], path_[p]), back = arc(path_[p], path_[p - 1]);
        forward_[p] = forward_[p - 1] + ahead;
        backward_[p] = backward_[p - 1] + back;
        magnitude_ += std::abs(ahead) + std::abs(back);
    }
    for (std::size_t p = 0; p < size; ++p) position_[static_cast<std::size_t>(path_[p])] = static_cast<int>(p);
    for (std::size_t q = 0; q < size; ++q) {
        int latest = -1;
        for (const int before : predecessors_[static_cast<std::size_t>(path_[q])])
            latest = std::max(latest, position_[static_cast<std::size_t>(before)]);
        latest_predecessor_[q] = latest;
    }
    // path[p..q] is free of precedence when no part of it has a predecessor at p or later; a
    // part ordered after another of the run through a third has that third inside the run too,
    // so the direct predecessors suffice. The run from p + 1 reaches at least as far.
    int reach = 0;
    for (int p = 0; p < static_cast<int>(size); ++p) {
        reach = std::max(reach, p);
        while (reach + 1 < static_cast<int>(size) && latest_predecessor_[static_cast<std::size_t>(reach) + 1] < p)
            ++reach;
        free_until_[static_cast<std::size_t>(p)] = reach;
    }
}

void TravelExchange::changed(int first, int last) {
    to_scan(first - rescan_, last);
    measure_path();
}

template <class Cost>
bool TravelExchange::scan(const std::vector<Cost>& cost, int h, std::uint64_t& priced) {
    // Six arcs of at most 2^28 each: the sum of a move's changes stays within 64 bits.
    using Sum = std::conditional_t<std::is_integral_v<Cost>, std::int64_t, double>;
    const Sum improvement = std::is_integral_v<Cost> ? Sum{0} : Sum(-1e-9);
    auto arc_of = [&](int x, int y) {
        return static_cast<Sum>(cost[static_cast<std::size_t>(x) * stride_ + static_cast<std::size_t>(y)]);
    };
    // A turned segment is priced from running sums: whole costs keep them exact, fractional ones
    // need a slack for their rounding, or a move that is no better could be taken forever.
    const Sum turn_improvement = std::is_integral_v<Cost> ? Sum{0} : Sum(-1e-9 - 1e-11 * magnitude_);
    auto turn_of = [&](int first, int last) { return static_cast<Sum>(turned(first, last)); };
    auto at = [&](int p) { return path_[static_cast<std::size_t>(p)]; };
    next_epoch();
    const int a = at(h);
    const int b = at(h + 1);
    const auto begin = path_.begin();
    for (int i = h + 1; i < n_ && i - h <= longest_; ++i) {
        const int e = at(i);
        for (const int later : successors_[static_cast<std::size_t>(e)]) mark_[static_cast<std::size_t>(later)] = epoch_;
        const int f = at(i + 1);
        const Sum cut = -arc_of(a, b) - arc_of(e, f);
        const Sum kept = arc_of(a, f) + cut;
        const bool left_turns = reversals_ && i > h + 1 && i <= free_until_[static_cast<std::size_t>(h) + 1];
        const Sum left_turn = left_turns ? turn_of(h + 1, i) : Sum{0};
        const int right_reach = reversals_ ? free_until_[static_cast<std::size_t>(i) + 1] : 0;
        for (int j = i + 1; j <= n_ && j - i <= longest_; ++j) {
            const int g = at(j);
            if (mark_[static_cast<std::size_t>(g)] == epoch_) break;  // g must follow a part of the left segment
            const int k = at(j + 1);
            const Sum kept_here = kept - arc_of(g, k);
            ++priced;
            if (kept_here + arc_of(g, b) + arc_of(e, k) < improvement) {
                std::rotate(begin + h + 1, begin + i + 1, begin + j + 1);
                changed(h, j);
                return true;
            }
            if (left_turns) {
                ++priced;
                if (kept_here + left_turn + arc_of(g, e) + arc_of(b, k) < turn_improvement) {
                    std::rotate(begin + h + 1, begin + i + 1, begin + j + 1);
                    std::reverse(begin + h + 1 + (j - i), begin + j + 1);
                    changed(h, j);
                    return true;
                }
            }
            if (j > i + 1 && j <= right_reach) {
                ++priced;
                if (cut - arc_of(g, k) + arc_of(a, g) + arc_of(f, b) + arc_of(e, k) + turn_of(i + 1, j) <
                    turn_improvement) {
                    std::rotate(begin + h + 1, begin + i + 1, begin + j + 1);
                    std::reverse(begin + h + 1, begin + h + 1 + (j - i));
                    changed(h, j);
                    return true;
                }
            }
        }
    }
    if (!reversals_) return false;
    // The 2-opt move: path[h+1..j] turned around.
    const int reach = std::min({free_until_[static_cast<std::size_t>(h) + 1], n_, h + longest_});
    for (int j = h + 2; j <= reach; ++j) {
        const int g = at(j), k = at(j + 1);
        ++priced;
        if (arc_of(a, g) + arc_of(b, k) - arc_of(a, b) - arc_of(g, k) + turn_of(h + 1, j) < turn_improvement) {
            std::reverse(begin + h + 1, begin + j + 1);
            changed(h, j);
            return true;
        }
    }
    return false;
}

double TravelExchange::descend(std::vector<int>& seq, RunTracker& tracker, Rng& rng, bool everywhere) {
    path_.front() = n_;
    std::copy(seq.begin(), seq.end(), path_.begin() + 1);
    path_.back() = n_ + 1;
    measure_path();
    if (everywhere) to_scan(0, n_);
    std::uint64_t priced = 0;
    while (!pending_.empty() && !tracker.should_stop()) {
        const std::size_t pick = std::uniform_int_distribution<std::size_t>(0, pending_.size() - 1)(rng);
        const int h = pending_[pick];
        pending_[pick] = pending_.back();
        pending_.pop_back();
        queued_[static_cast<std::size_t>(h)] = 0;
        if (whole_cost_.empty()) scan(cost_, h, priced);
        else scan(whole_cost_, h, priced);
        tracker.count_evaluations(priced);
        priced = 0;
    }
    for (const int h : pending_) queued_[static_cast<std::size_t>(h)] = 0;
    pending_.clear();
    std::copy(path_.begin() + 1, path_.end() - 1, seq.begin());
    return travel(seq);
}

bool TravelExchange::random_exchange(std::vector<int>& seq, int max_length, Rng& rng) {
    if (n_ < 2) return false;
    std::uniform_int_distribution<int> length(1, std::max(1, std::min(max_length, n_ - 1)));
    for (int attempt = 0; attempt < 100; ++attempt) {
        const int left = length(rng), right = length(rng);
        if (left + right > n_) continue;
        // The left segment is seq[h..h+left-1]; the right one follows it.
        const int h = std::uniform_int_distribution<int>(0, n_ - left - right)(rng);
        next_epoch();
        for (int p = h; p < h + left; ++p)
            for (const int later : successors_[static_cast<std::size_t>(seq[static_cast<std::size_t>(p)])])
                mark_[static_cast<std::size_t>(later)] = epoch_;
        bool legal = true;
        for (int p = h + left; p < h + left + right && legal; ++p)
            legal = mark_[static_cast<std::size_t>(seq[static_cast<std::size_t>(p)])] != epoch_;
        if (!legal) continue;
        std::rotate(seq.begin() + h, seq.begin() + h + left, seq.begin() + h + left + right);
        // Sequence position p is path position p + 1; the cuts were after path positions h and h + left + right.
        to_scan(h - rescan_, h + left + right);
        return true;
    }
    return false;
}

}  // namespace asmplan
