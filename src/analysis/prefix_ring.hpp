// Prefix sums of piecewise-constant frame samples in a window-bounded ring: the exact moving
// windows of the duty analysis and of the duty verdict (docs/report.md §1, docs/motors.md).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <vector>

namespace iwdsim::analysis::detail {

/// Rows of prefix sums (time, then one running integral per quantity), addressed by an absolute
/// row number; rows older than the longest window are dropped, so memory is window-bounded.
/// Rows live in fixed-size chunks held by shared ownership and never change once written, so a
/// copy (a session snapshot) shares every chunk with the original; the one chunk still being
/// filled is cloned by whichever copy writes into it next while the other holds it.
class PrefixRing {
 public:
  explicit PrefixRing(std::size_t stride) : stride_(stride) {}
  void push(const std::vector<double>& row) {
    const std::uint64_t abs = end();
    const std::size_t in_chunk = static_cast<std::size_t>(abs % kChunkRows);
    if (in_chunk == 0) {
      chunks_.push_back(std::make_shared<std::vector<double>>(kChunkRows * stride_));
    } else if (chunks_.back().use_count() > 1) {
      chunks_.back() = std::make_shared<std::vector<double>>(*chunks_.back());
    }
    std::copy(row.begin(), row.end(),
              chunks_.back()->begin() + static_cast<std::ptrdiff_t>(in_chunk * stride_));
    ++size_;
  }
  /// Row with absolute number `abs` (first_ <= abs < first_ + size_).
  const double* row(std::uint64_t abs) const {
    const std::size_t c = static_cast<std::size_t>(abs / kChunkRows - first_chunk_);
    return chunks_[c]->data() + static_cast<std::size_t>(abs % kChunkRows) * stride_;
  }
  void pop_front() {
    --size_;
    ++first_;
    if (first_ / kChunkRows > first_chunk_) {  // the first chunk holds no live row any more
      chunks_.pop_front();
      ++first_chunk_;
    }
  }
  std::uint64_t first() const { return first_; }
  std::uint64_t end() const { return first_ + size_; }

 private:
  static constexpr std::uint64_t kChunkRows = 1024;
  std::size_t stride_;
  std::deque<std::shared_ptr<std::vector<double>>> chunks_;  ///< chunk i: rows from
                                                             ///< (first_chunk_ + i) · kChunkRows
  std::uint64_t first_chunk_ = 0;
  std::size_t size_ = 0;
  std::uint64_t first_ = 0;
};

}  // namespace iwdsim::analysis::detail
