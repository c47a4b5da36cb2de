// SPDX-License-Identifier: Apache-2.0
// The saved plans of a product database (ProductStore's plans table): saved once, listed,
// deleted. A plan identical to one already saved (the same algorithm, objective, seed,
// options, sequence and program) is not stored again: its id is returned, so a re-run of the
// same request does not multiply the list.
#include "io/product_store.hpp"

#include <chrono>
#include <ctime>

#include "util/errors.hpp"

namespace asmplan {

namespace {

std::string now_utc() {
    const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buffer[32];
    std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buffer;
}

}  // namespace

std::int64_t ProductStore::save_plan(const SavedPlan& plan) {
    Transaction t(db_);
    // Under the writer's lock: a product replaced meanwhile has another id.
    const std::int64_t pid = product_id(plan.product);
    const std::string sequence = nlohmann::json(plan.sequence).dump();
    const std::string options = plan.options.dump();
    Statement same = db_.prepare(
        "SELECT id FROM plans WHERE product_id = ? AND algorithm = ? AND objective = ? AND seed = ? AND options = ? AND "
        "sequence = ? AND program = ? ORDER BY id LIMIT 1");
    same.bind(1, pid)
        .bind(2, plan.algorithm)
        .bind(3, plan.objective)
        .bind(4, static_cast<std::int64_t>(plan.seed))
        .bind(5, options)
        .bind(6, sequence)
        .bind(7, plan.program);
    if (same.step()) return same.integer(0);
    Statement s = db_.prepare(
        "INSERT INTO plans (product_id, created, algorithm, objective, seed, options, sequence, value, status, metrics, "
        "seconds, program) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id");
    s.bind(1, pid)
        .bind(2, plan.created.empty() ? now_utc() : plan.created)
        .bind(3, plan.algorithm)
        .bind(4, plan.objective)
        .bind(5, static_cast<std::int64_t>(plan.seed))
        .bind(6, options)
        .bind(7, sequence)
        .bind(8, plan.value)
        .bind(9, plan.status)
        .bind(10, plan.metrics.dump())
        .bind(11, plan.seconds)
        .bind(12, plan.program);
    const std::int64_t id = s.insert_returning_id();
    t.commit();
    return id;
}

void ProductStore::insert_plan_as_saved(const SavedPlan& plan) {
    Transaction t(db_);
    const std::int64_t pid = product_id(plan.product);
    db_.prepare(
           "INSERT INTO plans (id, product_id, created, algorithm, objective, seed, options, sequence, value, status, "
           "metrics, seconds, program) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")
        .bind(1, plan.id)
        .bind(2, pid)
        .bind(3, plan.created)
        .bind(4, plan.algorithm)
        .bind(5, plan.objective)
        .bind(6, static_cast<std::int64_t>(plan.seed))
        .bind(7, plan.options.dump())
        .bind(8, nlohmann::json(plan.sequence).dump())
        .bind(9, plan.value)
        .bind(10, plan.status)
        .bind(11, plan.metrics.dump())
        .bind(12, plan.seconds)
        .bind(13, plan.program)
        .run();
    t.commit();
}

void ProductStore::ids_kept() { schema_.after_explicit_ids(db_, "plans"); }

bool ProductStore::delete_plan(const std::string& product, std::int64_t id) {
    Transaction t(db_);
    const std::int64_t pid = product_id(product);
    Statement s = db_.prepare("DELETE FROM plans WHERE id = ? AND product_id = ? RETURNING id");
    const bool deleted = s.bind(1, id).bind(2, pid).step();
    s.run();
    t.commit();
    return deleted;
}

std::vector<SavedPlan> ProductStore::list_plans(const std::string& product) {
    const std::int64_t pid = product_id(product);
    std::vector<SavedPlan> out;
    Statement s = db_.prepare(
        "SELECT id, created, algorithm, objective, seed, options, sequence, value, status, metrics, seconds, program "
        "FROM plans WHERE product_id = ? ORDER BY id");
    s.bind(1, pid);
    while (s.step()) {
        SavedPlan p;
        p.id = s.integer(0);
        p.product = product;
        p.created = s.text(1);
        p.algorithm = s.text(2);
        p.objective = s.text(3);
        p.seed = static_cast<std::uint64_t>(s.integer(4));
        p.options = nlohmann::json::parse(s.text(5));
        p.sequence = nlohmann::json::parse(s.text(6)).get<std::vector<int>>();
        p.value = s.real(7);
        p.status = s.text(8);
        p.metrics = nlohmann::json::parse(s.text(9));
        p.seconds = s.real(10);
        p.program = s.text(11);
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace asmplan
