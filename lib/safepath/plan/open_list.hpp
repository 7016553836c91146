#pragma once
// safepath: internal (A*'s open list, behind astar.cpp; not installed)
// A*'s open list: a min-heap of (f, node) entries, at most one per node,
// popped least f first and equal f by least node, the order of
// std::priority_queue<std::pair<double, std::int32_t>, ..., std::greater<>>.
// It was A*'s largest cost, so unlike std::push_heap / std::pop_heap:
//   - pushing a node already in lowers its f in place (decrease-key), where
//     A* used to push a second entry and skip the stale one when popped:
//     half of all pops were stale at moderate alpha;
//   - an entry is one 128-bit integer whose unsigned order is that pair order
//     (f's bits mapped to an order-preserving integer, then the node): one
//     integer comparison, and the least child is chosen without a branch
//     (mispredicted branches were most of std::pop_heap's time);
//   - four children per node, half a binary heap's depth.
// The pop sequence is the lazy priority queue's with stale entries skipped:
// a node's entry there with the lowest f is the one kept here, and entries
// equal in the order are equal bit for bit (-0 is stored as +0). f must not
// be NaN; A*'s f never is.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace safepath::plan {

class OpenList {
 public:
  OpenList() = default;
  // For nodes 0 .. nodes - 1 (at most 2^31).
  explicit OpenList(std::size_t nodes) : pos_(nodes, kOut) {}

  // Empty, for nodes 0 .. nodes - 1, keeping the storage: in time of the
  // entries left unless the node count changes.
  void reset(std::size_t nodes) {
    if (pos_.size() == nodes) {
      for (Key k : a_) pos_[static_cast<std::size_t>(node_of(k))] = kOut;
    } else {
      pos_.assign(nodes, kOut);
    }
    a_.clear();
  }

  bool empty() const { return a_.empty(); }
  std::size_t size() const { return a_.size(); }
  void reserve(std::size_t n) { a_.reserve(n); }

  // Adds node with f, or if it is in the list already gives it f, which must
  // then not order after its present one.
  void push(double f, std::int32_t node) {
    const Key x = key(f, node);
    const std::int32_t at = pos_[static_cast<std::size_t>(node)];
    std::size_t i;
    if (at == kOut) {
      i = a_.size();
      a_.push_back(x);
    } else {
      i = static_cast<std::size_t>(at);
    }
    sift_up(i, x);
  }

  // The least entry's node and f (f for the tests); the list must not be empty.
  std::int32_t top_node() const { return node_of(a_.front()); }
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
    pos_[static_cast<std::size_t>(top_node())] = kOut;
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
      place(i, a_[c]);
      i = c;
    }
    sift_up(i, x);
  }

 private:
  __extension__ typedef unsigned __int128 Key;  // a GCC and Clang extension
  static constexpr std::size_t kD = 4;
  static constexpr std::uint64_t kSign = std::uint64_t(1) << 63;
  static constexpr std::int32_t kOut = -1;

  // f's bits with the sign bit flipped if positive, all bits flipped if
  // negative, order as f does; then the node, never negative. Adding +0 turns
  // -0 into +0, which compares equal to it.
  static Key key(double f, std::int32_t node) {
    const double z = f + 0.0;
    std::uint64_t b;
    std::memcpy(&b, &z, sizeof b);
    b ^= (std::uint64_t(0) - (b >> 63)) | kSign;
    return (Key(b) << 32) | static_cast<std::uint32_t>(node);
  }

  static std::int32_t node_of(Key k) { return static_cast<std::int32_t>(static_cast<std::uint32_t>(k)); }

  void place(std::size_t i, Key k) {
    a_[i] = k;
    pos_[static_cast<std::size_t>(node_of(k))] = static_cast<std::int32_t>(i);
  }

  // x into the hole at i, moving greater parents down until its place.
  void sift_up(std::size_t i, Key x) {
    while (i > 0) {
      const std::size_t p = (i - 1) / kD;
      if (!(x < a_[p])) break;
      place(i, a_[p]);
      i = p;
    }
    place(i, x);
  }

  std::vector<Key> a_;
  std::vector<std::int32_t> pos_;  // each node's index in a_, or kOut
};

}  // namespace safepath::plan
