// Items found by a loop over inputs split into thread blocks, kept in input order.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace pendular::core {

/// Output of a pass over n inputs run as blocks of consecutive inputs (one per OpenMP thread),
/// at most one item per input. Block t writes its items from first(t) on; gather() then moves
/// the blocks together in block order, so the items are in input order whatever the thread
/// count, and with one block nothing is copied. The storage only grows and is never
/// initialised (T must be trivially copyable), so a pass allocates nothing (and faults no
/// pages in) once the largest n has been seen.
template <class T>
class BlockOutput {
public:
    BlockOutput() = default;
    /// A copy holds the gathered items (what a block wrote before gather() is not copied).
    BlockOutput(const BlockOutput& o)
        : items_(std::make_unique_for_overwrite<T[]>(o.capacity_)),
          capacity_(o.capacity_),
          size_(o.size_),
          firsts_(o.firsts_),
          counts_(o.counts_) {
        std::copy(o.items_.get(), o.items_.get() + o.size_, items_.get());
    }
    BlockOutput& operator=(const BlockOutput& o) {
        if (this != &o) *this = BlockOutput(o);
        return *this;
    }
    BlockOutput(BlockOutput&&) noexcept = default;
    BlockOutput& operator=(BlockOutput&&) noexcept = default;

    /// Room for n inputs in `blocks` equal blocks; forgets the last items.
    void prepare(std::size_t n, int blocks) {
        firsts_.resize(static_cast<std::size_t>(blocks) + 1);
        for (int t = 0; t <= blocks; ++t)
            firsts_[static_cast<std::size_t>(t)] =
                n * static_cast<std::size_t>(t) / static_cast<std::size_t>(blocks);
        reserve(n);
    }
    /// Room for blocks that start at the given inputs (ascending; the last entry is the
    /// number of inputs); forgets the last items.
    void prepare(std::span<const std::size_t> firsts) {
        firsts_.assign(firsts.begin(), firsts.end());
        reserve(firsts_.back());
    }
    /// First input (and first item slot) of block t; first(blocks) is the number of inputs.
    std::size_t first(int t) const { return firsts_[static_cast<std::size_t>(t)]; }
    /// Where block t writes its items.
    T* block(int t) { return items_.get() + first(t); }
    /// Block t wrote this many items.
    void setCount(int t, std::size_t count) { counts_[static_cast<std::size_t>(t)] = count; }
    /// Items block t wrote (before gather()).
    std::size_t count(int t) const { return counts_[static_cast<std::size_t>(t)]; }
    /// Moves the blocks' items together, in block order.
    void gather() {
        std::size_t end = 0;
        for (std::size_t t = 0; t < counts_.size(); ++t) {
            const std::size_t from = firsts_[t], count = counts_[t];
            if (from != end)
                std::copy(items_.get() + from, items_.get() + from + count, items_.get() + end);
            end += count;
        }
        size_ = end;
    }

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    T* data() { return items_.get(); }
    const T* data() const { return items_.get(); }
    T& operator[](std::size_t a) { return items_[a]; }
    const T& operator[](std::size_t a) const { return items_[a]; }
    std::span<const T> items() const { return {items_.get(), size_}; }
    const T* begin() const { return items_.get(); }
    const T* end() const { return items_.get() + size_; }

private:
    void reserve(std::size_t n) {
        if (n > capacity_) {
            capacity_ = std::max(n, capacity_ + capacity_ / 2);
            items_ = std::make_unique_for_overwrite<T[]>(capacity_);
        }
        counts_.assign(firsts_.size() - 1, 0);
        size_ = 0;
    }

    std::unique_ptr<T[]> items_;
    std::size_t capacity_ = 0, size_ = 0;
    std::vector<std::size_t> firsts_{0}, counts_;
};

}  // namespace pendular::core
