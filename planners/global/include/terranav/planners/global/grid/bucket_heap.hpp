#pragma once
// Open list of the grid searches. Their keys f = g + h rise almost monotonically (exactly so for
// A* with a consistent heuristic; Theta*'s path 2 can dip below the key being expanded), so
// entries wait unsorted in buckets of f-width `width`, and the lowest non-empty bucket is sorted
// once when it becomes current (a few dozen entries): a push beyond it is an append, a pop takes
// its last entry. Keys at or below the current bucket are rare (a dozen per 10^4 pushes on
// terrain maps) and are inserted in order. The buckets cover a window of kWindow widths from a
// base; keys beyond it wait in an overflow list, which is spread over a new window from its
// least key when the window is used up, so any range of keys keeps the cost per entry flat.
// Entries come out in the order of a single priority queue on the same keys (equal keys
// aside), also for keys below the current bucket.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace terranav {

class BucketHeap {
 public:
  struct Entry {
    std::uint64_t key;  ///< smallest pops first
    float f;            ///< orders like key; chooses the bucket
    std::int32_t cell;
  };

  /// Empties the queue (keeping its memory); f values below f_base share the first bucket.
  void reset(double f_base, double width) {
    for (std::size_t b = 0; b < used_; ++b) buckets_[b].clear();
    overflow_.clear();
    base_ = f_base;
    inv_width_ = 1.0 / width;
    current_ = 0;
    used_ = 1;
    size_ = 0;
    if (buckets_.empty()) buckets_.resize(1);
  }

  bool empty() const { return size_ == 0; }

  void push(const Entry& e) {
    ++size_;
    const std::size_t b = bucketOf(e.f);
    if (b <= current_) {
      // Rare (Theta*'s path 2, or a key within the current bucket): keep the order.
      std::vector<Entry>& sorted = buckets_[current_];
      sorted.insert(std::upper_bound(sorted.begin(), sorted.end(), e, Greater{}), e);
      return;
    }
    append(b, e);
  }

  /// The entry pop() would return next if it is already at hand (nullptr when the current
  /// bucket is empty); lets a caller prefetch what it will touch.
  const Entry* peek() const {
    const std::vector<Entry>& sorted = buckets_[current_];
    return sorted.empty() ? nullptr : &sorted.back();
  }

  /// The entry with the smallest key; the queue must not be empty.
  Entry pop() {
    while (buckets_[current_].empty()) {
      if (current_ + 1 < used_)
        ++current_;
      else
        spreadOverflow();
      std::sort(buckets_[current_].begin(), buckets_[current_].end(), Greater{});
    }
    std::vector<Entry>& sorted = buckets_[current_];
    const Entry top = sorted.back();
    sorted.pop_back();
    --size_;
    return top;
  }

 private:
  static constexpr std::size_t kWindow = 1 << 16;
  static constexpr std::size_t kOverflow = kWindow;  ///< bucketOf's answer beyond the window
  static constexpr std::size_t kFirstCapacity = 16;  ///< buckets hold ~24 on the terrain maps

  struct Greater {
    bool operator()(const Entry& a, const Entry& b) const { return a.key > b.key; }
  };

  std::size_t bucketOf(float f) const {
    const double x = (static_cast<double>(f) - base_) * inv_width_;
    if (!(x > 0.0)) return 0;
    return x >= static_cast<double>(kWindow) ? kOverflow : static_cast<std::size_t>(x);
  }

  void append(std::size_t b, const Entry& e) {
    if (b == kOverflow) {
      overflow_.push_back(e);
      return;
    }
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    used_ = std::max(used_, b + 1);
    std::vector<Entry>& bucket = buckets_[b];
    // A fresh planner's first query would otherwise grow every bucket from one entry up.
    if (bucket.capacity() == 0) bucket.reserve(kFirstCapacity);
    bucket.push_back(e);
  }

  /// Every bucket is empty and entries remain: a new window starts at the least overflow key.
  void spreadOverflow() {
    spill_.swap(overflow_);
    overflow_.clear();
    float least = spill_.front().f;
    for (const Entry& e : spill_) least = std::min(least, e.f);
    base_ = least;
    current_ = 0;
    used_ = 1;
    for (const Entry& e : spill_) append(bucketOf(e.f), e);
    spill_.clear();
  }

  std::vector<std::vector<Entry>> buckets_;
  std::vector<Entry> overflow_, spill_;
  std::size_t current_ = 0, used_ = 0, size_ = 0;
  double base_ = 0.0, inv_width_ = 1.0;
};

}  // namespace terranav
