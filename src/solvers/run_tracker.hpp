// SPDX-License-Identifier: Apache-2.0
// Book-keeping every stochastic solver shares: counting evaluations, keeping the best sequence,
// recording the convergence history (one point per improvement), polling the stop condition,
// and, when more than one is asked for, the best distinct feasible sequences evaluated.
#pragma once

#include <limits>
#include <random>

#include "solvers/solver.hpp"

namespace asmplan {

using Rng = std::mt19937_64;

class RunTracker {
public:
    RunTracker(const Problem& pb, const Objective& obj, const StopCondition& stop, Observer* observer, int best_count = 1)
        : pb_(pb), obj_(obj), stop_(stop), observer_(observer), ranked_(best_count > 1 ? best_count : 0) {}

    /// The objective cost of `seq` (smaller is better); counts one evaluation.
    double evaluate(const std::vector<int>& seq) {
        const Metrics m = evaluate_metrics(seq);
        return obj_.cost(m);
    }
    Metrics evaluate_metrics(const std::vector<int>& seq) {
        Metrics m = asmplan::evaluate(pb_, seq);
        ++evaluations_;
        const double c = obj_.cost(m);
        if (m.feasible) ranked_.offer(seq, c);
        /// A feasible sequence beats every infeasible one whatever their costs (an objective
        /// without a violation term would otherwise keep a cheaper infeasible one); ties keep
        /// the earlier sequence, so the history is strictly improving.
        const bool better = best_.empty() || (m.feasible && !best_feasible_) ||
                            (m.feasible == best_feasible_ && c < best_cost_ - 1e-12 * (1 + std::abs(best_cost_)));
        if (better) {
            best_feasible_ = m.feasible;
            best_cost_ = c;
            best_ = seq;
            evaluations_to_best_ = evaluations_;
            seconds_to_best_ = stop_.elapsed();
            HistoryPoint h{evaluations_, iterations_, seconds_to_best_, c};
            history_.push_back(h);
            if (observer_) observer_->on_improvement(h);
        }
        // Initialisations that spend many evaluations before a first iteration report too.
        if (observer_ && (evaluations_ & 63) == 0) report_progress(false);
        return m;
    }
    /// Counts `k` evaluations done outside evaluate(): the cost differences of moves a local
    /// search computes without evaluating the whole sequence.
    void count_evaluations(std::uint64_t k) { evaluations_ += k; }
    void next_iteration() {
        ++iterations_;
        if (observer_) report_progress(true);
    }
    bool should_stop() const { return stop_.reached(evaluations_, iterations_, best_cost_); }
    double best_cost() const { return best_cost_; }
    const Objective& objective() const { return obj_; }
    const std::vector<int>& best() const { return best_; }
    std::uint64_t evaluations() const { return evaluations_; }
    std::uint64_t iterations() const { return iterations_; }

    /// The mean objective value of the solutions a solver holds at the end (its population,
    /// nests, memory or current point), for the "mean of the average fitness" of Mishra and Deb 2017 Table 2.
    void set_final_population(const std::vector<double>& costs) { final_costs_ = costs; }

    SolveResult finish() const {
        SolveResult r;
        r.best = best_;
        r.evaluations = evaluations_;
        r.iterations = iterations_;
        r.evaluations_to_best = evaluations_to_best_;
        r.seconds = stop_.elapsed();
        r.seconds_to_best = seconds_to_best_;
        r.history = history_;
        r.ranked = ranked_.ranking();
        finish_result(r, pb_, obj_);
        /// A run cut short before its first feasible sequence proves nothing about the product.
        r.status = !best_.empty() && r.metrics.feasible ? Status::Feasible : should_stop() ? Status::Stopped : Status::Infeasible;
        double sum = 0;
        for (double c : final_costs_) sum += obj_.sense == Sense::Minimize ? c : -c;
        r.population_mean_value = final_costs_.empty() ? r.value : sum / static_cast<double>(final_costs_.size());
        return r;
    }

private:
    void report_progress(bool at_iteration) {
        const double fraction = stop_.fraction_used(evaluations_, iterations_);
        if (fraction < 0) {
            if (!at_iteration || iterations_ % 1024 != 0) return;
        } else {
            const bool finished = fraction >= 1 && reported_fraction_ < 1;
            if (fraction < reported_fraction_ + 0.01 && !finished) return;
            reported_fraction_ = fraction;
        }
        observer_->on_progress(Progress{fraction, evaluations_, stop_.elapsed(), best_cost_});
    }

    const Problem& pb_;
    const Objective& obj_;
    /// A copy (its clock included), so a tracker built from a temporary condition stays valid.
    const StopCondition stop_;
    Observer* observer_;
    std::vector<int> best_;
    double best_cost_ = std::numeric_limits<double>::infinity();
    bool best_feasible_ = false;
    std::uint64_t evaluations_ = 0, iterations_ = 0, evaluations_to_best_ = 0;
    double seconds_to_best_ = 0;
    double reported_fraction_ = -1;
    std::vector<HistoryPoint> history_;
    std::vector<double> final_costs_;
    BestSequences ranked_;
};

}  // namespace asmplan
