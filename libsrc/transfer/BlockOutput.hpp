// Items found by a loop over inputs split into thread blocks, kept in input order.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <span>
#include <vector>

namespace pendular::transfer {

/// Output of a pass over n inputs run as `blocks` equal blocks (one per OpenMP thread), at most
/// one item per input. Block t writes its items from first(t) on; gather() then moves the
/// blocks together in block order, so the items are in input order whatever the thread count,
/// and with one block nothing is copied. The storage only grows and is never initialised (T
/// must be trivially copyable), so a pass allocates nothing once the largest n has been seen.
template <class T>
class BlockOutput {
public:
    /// Room for n inputs in `blocks` blocks; forgets the last items.
    void prepare(std::size_t n, int blocks) {
        if (n > capacity_) {
            capacity_ = std::max(n, capacity_ + capacity_ / 2);
            items_ = std::make_unique_for_overwrite<T[]>(capacity_);
        }
        n_ = n;
        blocks_ = blocks;
        counts_.assign(static_cast<std::size_t>(blocks), 0);
        size_ = 0;
    }
    /// First input (and first item slot) of block t.
    std::size_t first(int t) const {
        return n_ * static_cast<std::size_t>(t) / static_cast<std::size_t>(blocks_);
    }
    /// Where block t writes its items.
    T* block(int t) { return items_.get() + first(t); }
    /// Block t wrote this many items.
    void setCount(int t, std::size_t count) { counts_[static_cast<std::size_t>(t)] = count; }
    /// Moves the blocks' items together, in block order.
    void gather() {
        std::size_t end = 0;
        for (int t = 0; t < blocks_; ++t) {
            const std::size_t from = first(t), count = counts_[static_cast<std::size_t>(t)];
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
    std::unique_ptr<T[]> items_;
    std::size_t capacity_ = 0, n_ = 0, size_ = 0;
    int blocks_ = 1;
    std::vector<std::size_t> counts_;
};

}  // namespace pendular::transfer
