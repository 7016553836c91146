#pragma once
// safepath: internal (A*'s open list, behind astar.cpp; not installed)
// A*'s open list: a min-heap of (f, node) entries popped in the order of
// std::priority_queue<std::pair<double, std::int32_t>, ..., std::greater<>>,
// least f first and equal f by least node. It was A*'s largest cost, mostly
// mispredicted branches choosing children, so unlike std::pop_heap:
//   - an entry is one 128-bit integer whose unsigned order is that pair order
//     (f's bits mapped to an order-preserving integer, then the node): one
//     integer comparison, and the least child is chosen without a branch;
//   - four children per node, half a binary heap's depth.
// Any correct heap pops the least entry, and entries equal in that order are
// equal bit for bit (-0 is stored as +0), so the pop sequence is the priority
// queue's. f must not be NaN; A*'s f never is.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace safepath::plan {

class OpenList {
 public:
  bool empty() const { return a_.empty(); }
  std::size_t size() const { return a_.size(); }
  void clear() { a_.clear(); }  // keeps the storage
  void reserve(std::size_t n) { a_.reserve(n); }

  void push(double f, std::int32_t node) {
    const Key x = key(f, node);
    std::size_t i = a_.size();
    a_.push_back(x);
    while (i > 0) {
      const std::size_t p = (i - 1) / kD;
      if (!(x < a_[p])) break;
      a_[i] = a_[p];
      i = p;
    }
    a_[i] = x;
  }

  // The least entry's node and f (f for the tests); the list must not be empty.
  std::int32_t top_node() const { return static_cast<std::int32_t>(static_cast<std::uint32_t>(a_.front()) ^ kNodeSign); }
  double top_f() const {
    std::uint64_t b = static_cast<std::uint64_t>(a_.front() >> 32);
    b ^= (b >> 63) ? kSign : ~std::uint64_t(0);
    double f;
    std::memcpy(&f, &b, sizeof f);
    return f;
  }

  // Removes the least entry; the list must not be empty. The hole left at the
  // root sinks along least children to a leaf, and the last entry rises into
  // it from there: it is usually among the largest, so it rises little, and
  // the way down compares children only.
  void pop() {
    const Key x = a_.back();
    a_.pop_back();
    const std::size_t n = a_.size();
    if (n == 0) return;
    std::size_t i = 0;
    for (;;) {
      std::size_t c = kD * i + 1;
      if (c + kD <= n) {
        // A tournament of the four: three comparisons, two levels deep.
        const std::size_t l = c + (a_[c + 1] < a_[c]);
        const std::size_t r = c + 2 + (a_[c + 3] < a_[c + 2]);
        c = a_[r] < a_[l] ? r : l;
      } else if (c < n) {
        for (std::size_t k = c + 1; k < n; ++k)
          if (a_[k] < a_[c]) c = k;
      } else {
        break;
      }
      a_[i] = a_[c];
      i = c;
    }
    while (i > 0) {
      const std::size_t p = (i - 1) / kD;
      if (!(x < a_[p])) break;
      a_[i] = a_[p];
      i = p;
    }
    a_[i] = x;
  }

 private:
  __extension__ typedef unsigned __int128 Key;  // a GCC and Clang extension
  static constexpr std::size_t kD = 4;
  static constexpr std::uint64_t kSign = std::uint64_t(1) << 63;
  static constexpr std::uint32_t kNodeSign = std::uint32_t(1) << 31;

  // f's bits with the sign bit flipped if positive, all bits flipped if
  // negative, order as f does; flipping the node's sign bit orders it as a
  // signed integer. Adding +0 turns -0 into +0, which compares equal to it.
  static Key key(double f, std::int32_t node) {
    const double z = f + 0.0;
    std::uint64_t b;
    std::memcpy(&b, &z, sizeof b);
    b ^= (std::uint64_t(0) - (b >> 63)) | kSign;
    return (Key(b) << 32) | (static_cast<std::uint32_t>(node) ^ kNodeSign);
  }

  std::vector<Key> a_;
};

}  // namespace safepath::plan
