#pragma once
// Small container helpers the studies' tables share.
#include <algorithm>
#include <vector>

namespace safepath::core {

// Appends x unless v holds it already: a list of names in first-seen order.
template <class T>
void append_unique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

}  // namespace safepath::core
