// SPDX-License-Identifier: Apache-2.0
// A set of part indices of one product: a bit set of n bits stored in 64-bit words.
//
// Every set of a Problem has the problem's width, so the binary operations assume equal widths.
// Up to 128 parts the words live inside the object (no allocation when a set is copied, which the
// constructive heuristics do at every step); larger products keep them on the heap. The exact DP
// of solvers/exact.cpp keeps its own single-word masks, which is why it is limited to 64 parts.
#pragma once

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>

namespace asmplan {

class PartSet {
public:
    using Word = std::uint64_t;
    static constexpr int word_bits = 64;

    PartSet() = default;
    // An empty set able to hold parts 0..n-1.
    explicit PartSet(int n) : size_(n), words_(word_count_for(n)) {
        if (words_ > inline_words) heap_ = std::make_unique<Word[]>(words_);
    }
    PartSet(const PartSet& other) : size_(other.size_), words_(other.words_) {
        if (words_ > inline_words) heap_ = std::make_unique<Word[]>(words_);
        std::memcpy(data(), other.data(), words_ * sizeof(Word));
    }
    PartSet(PartSet&& other) noexcept { take(other); }
    PartSet& operator=(const PartSet& other) {
        if (this == &other) return *this;
        if (words_ != other.words_) {
            heap_.reset();
            words_ = other.words_;
            if (words_ > inline_words) heap_ = std::make_unique<Word[]>(words_);
        }
        size_ = other.size_;
        std::memcpy(data(), other.data(), words_ * sizeof(Word));
        return *this;
    }
    PartSet& operator=(PartSet&& other) noexcept {
        if (this != &other) take(other);
        return *this;
    }

    // All of parts 0..n-1.
    static PartSet full(int n) {
        PartSet s(n);
        for (int p = 0; p < n; ++p) s.insert(p);
        return s;
    }

    int width() const { return size_; }
    std::size_t word_count() const { return words_; }
    Word word(std::size_t k) const { return data()[k]; }

    bool contains(int p) const { return (data()[index(p)] >> shift(p)) & 1u; }
    void insert(int p) { data()[index(p)] |= Word{1} << shift(p); }
    void erase(int p) { data()[index(p)] &= ~(Word{1} << shift(p)); }
    void clear() { std::fill_n(data(), words_, Word{0}); }

    bool none() const {
        const Word* w = data();
        for (std::size_t k = 0; k < words_; ++k)
            if (w[k]) return false;
        return true;
    }
    int count() const {
        const Word* w = data();
        int c = 0;
        for (std::size_t k = 0; k < words_; ++k) c += std::popcount(w[k]);
        return c;
    }
    bool intersects(const PartSet& o) const {
        const Word *a = data(), *b = o.data();
        for (std::size_t k = 0; k < words_; ++k)
            if (a[k] & b[k]) return true;
        return false;
    }
    // Whether every member of this set is in `o`.
    bool is_subset_of(const PartSet& o) const {
        const Word *a = data(), *b = o.data();
        for (std::size_t k = 0; k < words_; ++k)
            if (a[k] & ~b[k]) return false;
        return true;
    }
    // The number of members of this set that are not in `o`.
    int count_outside(const PartSet& o) const {
        const Word *a = data(), *b = o.data();
        int c = 0;
        for (std::size_t k = 0; k < words_; ++k) c += std::popcount(a[k] & ~b[k]);
        return c;
    }

    PartSet& operator|=(const PartSet& o) {
        Word* a = data();
        const Word* b = o.data();
        for (std::size_t k = 0; k < words_; ++k) a[k] |= b[k];
        return *this;
    }
    PartSet& operator&=(const PartSet& o) {
        Word* a = data();
        const Word* b = o.data();
        for (std::size_t k = 0; k < words_; ++k) a[k] &= b[k];
        return *this;
    }
    // Removes the members of `o`.
    PartSet& operator-=(const PartSet& o) {
        Word* a = data();
        const Word* b = o.data();
        for (std::size_t k = 0; k < words_; ++k) a[k] &= ~b[k];
        return *this;
    }
    friend PartSet operator|(PartSet a, const PartSet& b) { return a |= b; }
    friend PartSet operator&(PartSet a, const PartSet& b) { return a &= b; }
    friend PartSet operator-(PartSet a, const PartSet& b) { return a -= b; }
    PartSet with(int p) const {
        PartSet s(*this);
        s.insert(p);
        return s;
    }
    PartSet without(int p) const {
        PartSet s(*this);
        s.erase(p);
        return s;
    }

    friend bool operator==(const PartSet& a, const PartSet& b) {
        return a.words_ == b.words_ && std::equal(a.data(), a.data() + a.words_, b.data());
    }

    // Calls f(p) for every member p, in increasing order.
    template <class F>
    void for_each(F&& f) const {
        const Word* w = data();
        for (std::size_t k = 0; k < words_; ++k)
            for (Word bits = w[k]; bits; bits &= bits - 1)
                f(static_cast<int>(k * word_bits) + std::countr_zero(bits));
    }

    std::size_t hash() const {
        const Word* w = data();
        std::uint64_t h = 0x9e3779b97f4a7c15ull ^ words_;
        for (std::size_t k = 0; k < words_; ++k) {
            h ^= w[k] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h *= 0xbf58476d1ce4e5b9ull;
        }
        return static_cast<std::size_t>(h ^ (h >> 31));
    }

private:
    static constexpr std::size_t inline_words = 2;
    static std::size_t word_count_for(int n) { return n <= 0 ? 1 : (static_cast<std::size_t>(n) + word_bits - 1) / word_bits; }
    static std::size_t index(int p) { return static_cast<std::size_t>(p) / word_bits; }
    static unsigned shift(int p) { return static_cast<unsigned>(p) % word_bits; }
    // Leaves `other` an empty one-word set, so it stays usable.
    void take(PartSet& other) noexcept {
        size_ = other.size_;
        words_ = other.words_;
        heap_ = std::move(other.heap_);
        std::memcpy(inline_, other.inline_, sizeof inline_);
        other.size_ = 0;
        other.words_ = 1;
        other.inline_[0] = other.inline_[1] = 0;
    }
    Word* data() { return heap_ ? heap_.get() : inline_; }
    const Word* data() const { return heap_ ? heap_.get() : inline_; }

    int size_ = 0;
    std::size_t words_ = 1;
    Word inline_[inline_words] = {};
    std::unique_ptr<Word[]> heap_;
};

}  // namespace asmplan

template <>
struct std::hash<asmplan::PartSet> {
    std::size_t operator()(const asmplan::PartSet& s) const noexcept { return s.hash(); }
};
