// SPDX-License-Identifier: Apache-2.0
// The branch and bound's dominance memo (solvers/branch_and_bound.cpp): a value per search
// state (the set placed, the last part, the direction and tool runs), for millions of states.
// An open-addressing table with linear probing keeps each state's key and value in one run of
// 64-bit words, so a lookup usually touches one cache line, with no allocation per state; a
// node-based std::unordered_map took a third of the search's time in its cache misses. Split in
// 64 shards, each behind its own lock when threads share the memo (chosen by the hash's high
// bits), so two threads rarely wait for each other.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <optional>
#include <type_traits>
#include <vector>

#include "constraints/part_set.hpp"
#include "util/optional_lock.hpp"

namespace asmplan {

template <class Value>
class StateMemo {
    static_assert(std::is_trivially_copyable_v<Value>);

public:
    /// `words`: the word count of the product's part sets.
    StateMemo(std::size_t words, bool concurrent)
        : words_(words), stride_(words + key_extra + value_words), concurrent_(concurrent) {}

    /// Calls `visit(Value&, bool inserted)` on the state's value, inserting `initial` first when
    /// the state is new, under the shard's lock; returns what `visit` returns.
    template <class Visit>
    bool visit(const PartSet& set, int last, std::uint8_t dir_run, std::uint64_t tool_run, const Value& initial, Visit&& visit) {
        const Key key = key_of(set, last, dir_run, tool_run);
        Shard& shard = shards_[key.hash >> 58];
        const OptionalLock lock(shard.mutex, concurrent_);
        if ((shard.used + 1) * 2 > shard.capacity()) grow(shard);
        std::uint64_t* s = probe(shard, key, set);
        const bool inserted = s[0] == 0;
        Value v = initial;
        if (inserted) {
            s[0] = key.hash;
            s[1] = key.tag;
            s[2] = key.tool_run;
            for (std::size_t k = 0; k < words_; ++k) s[key_extra + k] = set.word(k);
            ++shard.used;
        } else {
            std::memcpy(static_cast<void*>(&v), s + key_extra + words_, sizeof(Value));
        }
        const bool result = visit(v, inserted);
        std::memcpy(s + key_extra + words_, &v, sizeof(Value));
        return result;
    }

    /// The state's value, if it is in the memo.
    std::optional<Value> find(const PartSet& set, int last, std::uint8_t dir_run, std::uint64_t tool_run) const {
        const Key key = key_of(set, last, dir_run, tool_run);
        const Shard& shard = shards_[key.hash >> 58];
        const OptionalLock lock(shard.mutex, concurrent_);
        if (shard.slots.empty()) return std::nullopt;
        const std::uint64_t* s = probe(shard, key, set);
        if (s[0] == 0) return std::nullopt;
        Value v;
        std::memcpy(static_cast<void*>(&v), s + key_extra + words_, sizeof(Value));
        return v;
    }

    /// The bytes the tables hold (what the memory budget counts).
    std::size_t bytes() const { return bytes_.load(std::memory_order_relaxed); }

private:
    static constexpr std::size_t key_extra = 3;  // hash, last and direction run, tool run
    static constexpr std::size_t value_words = (sizeof(Value) + 7) / 8;
    static constexpr std::size_t shard_count = 64;
    static constexpr std::size_t first_capacity = 256;

    // A cache line each: a lock taken by one thread does not slow another's on the next shard.
    struct alignas(64) Shard {
        mutable std::mutex mutex;
        std::vector<std::uint64_t> slots;
        std::size_t used = 0;
        std::size_t stride = 1;
        std::size_t capacity() const { return slots.size() / stride; }
    };

    struct Key {
        std::uint64_t hash;
        std::uint64_t tag;  // the last part and the direction run
        std::uint64_t tool_run;
    };
    static Key key_of(const PartSet& set, int last, std::uint8_t dir_run, std::uint64_t tool_run) {
        std::uint64_t h = set.hash();
        h ^= (static_cast<std::uint64_t>(static_cast<std::uint32_t>(last)) * 0x9e3779b97f4a7c15ull) + (h << 6) + (h >> 2);
        h ^= (tool_run * 0xbf58476d1ce4e5b9ull) + dir_run + (h << 6) + (h >> 2);
        h *= 0x94d049bb133111ebull;
        h ^= h >> 29;
        if (h == 0) h = 1;  // 0 marks an empty slot
        return {h, static_cast<std::uint64_t>(static_cast<std::uint32_t>(last)) | std::uint64_t{dir_run} << 32, tool_run};
    }
    // The state's slot, or the empty slot where it would go.
    template <class S>
    auto probe(S& shard, const Key& key, const PartSet& set) const -> decltype(shard.slots.data()) {
        const std::size_t mask = shard.capacity() - 1;
        for (std::size_t slot = (key.hash >> 6) & mask;; slot = (slot + 1) & mask) {
            auto* s = shard.slots.data() + slot * stride_;
            if (s[0] == 0) return s;
            if (s[0] != key.hash || s[1] != key.tag || s[2] != key.tool_run) continue;
            bool same = true;
            for (std::size_t k = 0; k < words_ && same; ++k) same = s[key_extra + k] == set.word(k);
            if (same) return s;
        }
    }

    void grow(Shard& shard) {
        const std::size_t old_capacity = shard.slots.empty() ? 0 : shard.capacity();
        const std::size_t capacity = old_capacity == 0 ? first_capacity : 2 * old_capacity;
        std::vector<std::uint64_t> slots(capacity * stride_, 0);
        const std::size_t mask = capacity - 1;
        for (std::size_t old = 0; old < old_capacity; ++old) {
            const std::uint64_t* s = shard.slots.data() + old * stride_;
            if (s[0] == 0) continue;
            std::size_t slot = (s[0] >> 6) & mask;
            while (slots[slot * stride_] != 0) slot = (slot + 1) & mask;
            std::memcpy(slots.data() + slot * stride_, s, stride_ * sizeof(std::uint64_t));
        }
        bytes_.fetch_add((capacity - old_capacity) * stride_ * sizeof(std::uint64_t), std::memory_order_relaxed);
        shard.slots = std::move(slots);
        shard.stride = stride_;
    }

    std::size_t words_;
    std::size_t stride_;
    bool concurrent_;
    std::array<Shard, shard_count> shards_;
    std::atomic<std::size_t> bytes_{0};
};

}  // namespace asmplan
