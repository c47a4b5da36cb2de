// SPDX-License-Identifier: Apache-2.0
#include "collision/joint_path_planner.hpp"

#include <fmt/format.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <functional>
#include <memory>
#include <mutex>

namespace asmplan {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL's generators take 32-bit seeds; the two halves of ours are folded together.
std::uint_fast32_t seed32(std::uint64_t seed, std::uint64_t salt) {
    const std::uint64_t mixed = (seed ^ (salt * 0x9E3779B97F4A7C15ULL)) * 0xBF58476D1CE4E5B9ULL;
    return static_cast<std::uint_fast32_t>((mixed >> 32) ^ (mixed & 0xFFFFFFFFULL)) | 1U;
}

JointAngles joints_of(const ob::State* state) {
    const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    JointAngles q{};
    for (std::size_t k = 0; k < q.size(); ++k) q[k] = values[k];
    return q;
}

class SeededSampler : public ob::RealVectorStateSampler {
public:
    SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
        rng_.setLocalSeed(seed);
    }
};

class SeededSimplifier : public og::PathSimplifier {
public:
    SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) {
        rng_.setLocalSeed(seed);
    }
};

// The pose check both the planner's states and its edges use: clear of the cell, counted.
struct PoseCheck {
    const CellWorld& world;
    const std::string& tool;
    const MotionParts* parts;
    std::size_t poses = 0;
    bool clear(const JointAngles& q) {
        ++poses;
        return world.contacts(q, tool, {}, "", parts).empty();
    }
};

// An edge is the program's own joint move: valid when each of its check's samples is clear.
class EdgeValidator : public ob::MotionValidator {
public:
    EdgeValidator(ob::SpaceInformation* si, const MoveSampler& sampler, const Pose& tcp, PoseCheck& check)
        : ob::MotionValidator(si), sampler_(sampler), tcp_(tcp), check_(check) {}

    bool checkMotion(const ob::State* from, const ob::State* to) const override {
        std::pair<ob::State*, double> unused{nullptr, 0};
        return checkMotion(from, to, unused);
    }

    bool checkMotion(const ob::State* from, const ob::State* to, std::pair<ob::State*, double>& last_valid) const override {
        const std::vector<MoveSample> samples = sampler_.joint_move(joints_of(from), joints_of(to), tcp_);
        // The first sample is `from`, already valid; the rest are checked in order.
        for (std::size_t k = 1; k < samples.size(); ++k) {
            if (check_.clear(samples[k].joints)) continue;
            const MoveSample& good = samples[k - 1];
            if (last_valid.first) {
                auto* values = last_valid.first->as<ob::RealVectorStateSpace::StateType>()->values;
                for (std::size_t a = 0; a < good.joints.size(); ++a) values[a] = good.joints[a];
            }
            last_valid.second = good.s;
            ++invalid_;
            return false;
        }
        ++valid_;
        return true;
    }

private:
    const MoveSampler& sampler_;
    Pose tcp_;
    PoseCheck& check_;
};

void quiet_ompl() {
    static std::once_flag once;
    std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

}  // namespace

JointPath plan_joint_path(const CellWorld& world, const RobotArm& arm, const JointAngles& from, const JointAngles& to,
                          const Pose& tcp, const std::string& tool, const JointPathOptions& options, const MotionParts* parts) {
    JointPath out;
    for (const JointAngles* end : {&from, &to}) {
        const std::vector<Contact> contacts = world.contacts(*end, tool, {}, "", parts);
        if (contacts.empty()) continue;
        out.blocking = contacts.front();
        out.failure = fmt::format("the move's {} itself collides: {} hits {}", end == &from ? "start" : "target",
                                  out.blocking.body, out.blocking.obstacle);
        return out;
    }
    quiet_ompl();
    auto space = std::make_shared<ob::RealVectorStateSpace>(robot_axes);
    ob::RealVectorBounds bounds(robot_axes);
    for (std::size_t k = 0; k < static_cast<std::size_t>(robot_axes); ++k) {
        bounds.setLow(k, arm.joints[k].lower_deg);
        bounds.setHigh(k, arm.joints[k].upper_deg);
    }
    space->setBounds(bounds);
    const std::uint_fast32_t sampler_seed = seed32(options.seed, 1);
    space->setStateSamplerAllocator(
        [sampler_seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, sampler_seed); });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    PoseCheck check{world, tool, parts};
    const MoveSampler sampler(arm, options.steps);
    si->setStateValidityChecker(
        [&check, &si](const ob::State* s) { return si->satisfiesBounds(s) && check.clear(joints_of(s)); });
    si->setMotionValidator(std::make_shared<EdgeValidator>(si.get(), sampler, tcp, check));
    si->setup();

    ob::ScopedState<> start(space), goal(space);
    for (std::size_t k = 0; k < static_cast<std::size_t>(robot_axes); ++k) {
        start[k] = from[k];
        goal[k] = to[k];
    }
    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    problem->setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<og::RRTConnect>(si);
    planner->setNearestNeighbors<ompl::NearestNeighborsLinear>();
    planner->setProblemDefinition(problem);
    planner->setup();
    int iterations = 0;
    const int budget = options.max_iterations;
    const ob::PlannerStatus status =
        planner->solve(ob::PlannerTerminationCondition([&iterations, budget] { return ++iterations > budget; }));
    out.iterations = std::min(iterations, budget);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
        out.poses_checked = check.poses;
        out.failure = fmt::format("no collision-free path within {} iterations of RRT-Connect ({} poses checked)", budget,
                                  out.poses_checked);
        return out;
    }
    const og::PathGeometric raw(*problem->getSolutionPath()->as<og::PathGeometric>());
    og::PathGeometric path(raw);
    SeededSimplifier simplifier(si, seed32(options.seed, 2));
    simplifier.reduceVertices(path, static_cast<unsigned>(options.simplify_attempts));
    // Only vertex to vertex: a shortcut between points inside two edges would keep the rest of
    // those edges unchecked as edges of their own, and the program's check samples every
    // edge from its own ends.
    const auto edges_clear = [&](const og::PathGeometric& p) {
        for (std::size_t k = 1; k < p.getStateCount(); ++k)
            if (!si->checkMotion(p.getState(k - 1), p.getState(k))) return false;
        return true;
    };
    const og::PathGeometric& chosen = edges_clear(path) ? path : raw;
    for (std::size_t k = 1; k + 1 < chosen.getStateCount(); ++k) out.via.push_back(joints_of(chosen.getState(k)));
    out.found = true;
    out.poses_checked = check.poses;
    return out;
}

}  // namespace asmplan
