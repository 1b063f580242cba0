#pragma once
// Open list of the grid searches. Their keys f = g + h rise almost monotonically (exactly so for
// A* with a consistent heuristic; Theta*'s path 2 can dip below the key being expanded), so
// entries wait unsorted in buckets of f-width `width` and only the lowest non-empty bucket is a
// binary heap: a push beyond it is an append, a pop sifts through one bucket. Entries come out
// in the order a single binary heap on the same keys would give (equal keys aside), also for
// keys below the current bucket, which join its heap.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace terranav {

class BucketHeap {
 public:
  struct Entry {
    std::uint64_t key;  ///< smallest pops first
    float g;
    std::int32_t cell;
  };

  /// Empties the queue (keeping its memory); f values below f_base share the first bucket.
  void reset(double f_base, double width) {
    for (std::size_t b = 0; b < used_; ++b) buckets_[b].clear();
    base_ = f_base;
    inv_width_ = 1.0 / width;
    current_ = 0;
    used_ = 1;
    size_ = 0;
    if (buckets_.empty()) buckets_.resize(1);
  }

  bool empty() const { return size_ == 0; }

  /// f must order like key (the searches pack f into the key's high bits).
  void push(const Entry& e, float f) {
    ++size_;
    const std::size_t b = bucketOf(f);
    if (b <= current_) {
      std::vector<Entry>& heap = buckets_[current_];
      heap.push_back(e);
      std::push_heap(heap.begin(), heap.end(), Greater{});
      return;
    }
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    used_ = std::max(used_, b + 1);
    buckets_[b].push_back(e);
  }

  /// The entry with the smallest key; the queue must not be empty.
  Entry pop() {
    while (buckets_[current_].empty()) {
      ++current_;
      std::make_heap(buckets_[current_].begin(), buckets_[current_].end(), Greater{});
    }
    std::vector<Entry>& heap = buckets_[current_];
    std::pop_heap(heap.begin(), heap.end(), Greater{});
    const Entry top = heap.back();
    heap.pop_back();
    --size_;
    return top;
  }

 private:
  /// Keys beyond this many buckets share the last one (which is then simply a heap).
  static constexpr std::size_t kMaxBuckets = 1 << 16;

  struct Greater {
    bool operator()(const Entry& a, const Entry& b) const { return a.key > b.key; }
  };

  std::size_t bucketOf(float f) const {
    const double x = (static_cast<double>(f) - base_) * inv_width_;
    if (!(x > 0.0)) return 0;
    return x >= static_cast<double>(kMaxBuckets - 1) ? kMaxBuckets - 1
                                                     : static_cast<std::size_t>(x);
  }

  std::vector<std::vector<Entry>> buckets_;
  std::size_t current_ = 0, used_ = 0, size_ = 0;
  double base_ = 0.0, inv_width_ = 1.0;
};

}  // namespace terranav
