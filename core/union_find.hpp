#pragma once
// Disjoint sets over 0..n-1 with path halving. The smaller index of two merged roots becomes the
// root, so the structure (and anything labelled by root) does not depend on the order of unions
// beyond the unions themselves.

#include <algorithm>
#include <numeric>
#include <vector>

namespace fa {

class UnionFind {
 public:
  explicit UnionFind(int size = 0) { reset(size); }

  //! Every element in its own set again; reuses the storage.
  void reset(int size) {
    parent_.resize(size);
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int find(int x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  //! Merges the sets of a and b; false when they were one set already.
  bool unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

 private:
  std::vector<int> parent_;
};

}  // namespace fa
