// SPDX-License-Identifier: Apache-2.0
// A hash map that several threads of one search read and write at once: 64 shards, each an
// std::unordered_map behind its own lock, chosen by the key's hash, so two threads rarely wait
// for each other. With one thread (concurrent = false) no lock is taken. Used by the branch
// and bound (solvers/branch_and_bound.cpp) for its dominance memo and its dead sets.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <mutex>
#include <unordered_map>
#include <utility>

#include "util/optional_lock.hpp"

namespace asmplan {

template <class Key, class Value, class Hash>
class ShardedMap {
public:
    explicit ShardedMap(bool concurrent) : concurrent_(concurrent) {}

    /// Calls `visit(Value&, bool inserted)` on the key's value, inserting `initial` first when the
    /// key is new, under the shard's lock; returns what `visit` returns.
    template <class Visit>
    auto visit(const Key& key, Value initial, Visit&& visit) {
        const std::size_t hash = Hash{}(key);
        Shard& shard = shards_[shard_of(hash)];
        const OptionalLock lock(shard.mutex, concurrent_);
        auto [it, inserted] = shard.map.try_emplace(key, std::move(initial));
        if (inserted) size_.fetch_add(1, std::memory_order_relaxed);
        return visit(it->second, inserted);
    }

    bool contains(const Key& key) const {
        const Shard& shard = shards_[shard_of(Hash{}(key))];
        const OptionalLock lock(shard.mutex, concurrent_);
        return shard.map.count(key) != 0;
    }

    void insert(const Key& key, Value value) {
        visit(key, std::move(value), [](Value&, bool) { return true; });
    }

    std::size_t size() const { return size_.load(std::memory_order_relaxed); }

private:
    struct alignas(64) Shard {
        mutable std::mutex mutex;
        std::unordered_map<Key, Value, Hash> map;
    };
    static constexpr std::size_t shard_count = 64;
    // The high bits: the maps inside use the low ones for their buckets.
    static std::size_t shard_of(std::size_t hash) { return (hash >> 58) % shard_count; }

    std::array<Shard, shard_count> shards_;
    std::atomic<std::size_t> size_{0};
    bool concurrent_;
};

}  // namespace asmplan
