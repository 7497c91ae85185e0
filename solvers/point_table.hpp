// An exact paper point → index table (point_key's bits, so −0 and +0 are one point), for the prepared
// move costs, whose every call looks up both ends. Open addressing with linear probing over a
// power-of-two table kept at most half full, the key mixed by SplitMix64's finaliser: a lookup is one
// mix and, mostly, one compare. std::unordered_map's prime-modulo buckets and node chains were a fifth
// of a plan's CPU time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "solvers/point_key.hpp"

namespace aisketch {

class PointTable {
 public:
  static constexpr std::size_t npos = SIZE_MAX;

  PointTable() { rehash(16); }
  void reserve(std::size_t n) {
    while (2 * n > slots_.size()) rehash(2 * slots_.size());
  }
  // The point's index and whether it is new; new points are numbered 0, 1, … in the order inserted.
  std::pair<std::size_t, bool> insert(const Vec2& p) {
    if (2 * (keys_.size() + 1) > slots_.size()) rehash(2 * slots_.size());
    const PointKey k = point_key(p);
    for (std::size_t s = slot_of(k);; s = (s + 1) & mask_) {
      if (slots_[s] == 0) {
        keys_.push_back(k);
        slots_[s] = keys_.size();
        return {keys_.size() - 1, true};
      }
      if (keys_[slots_[s] - 1] == k) return {slots_[s] - 1, false};
    }
  }
  std::size_t find(const Vec2& p) const {
    const PointKey k = point_key(p);
    for (std::size_t s = slot_of(k);; s = (s + 1) & mask_) {
      if (slots_[s] == 0) return npos;
      if (keys_[slots_[s] - 1] == k) return slots_[s] - 1;
    }
  }
  std::size_t size() const { return keys_.size(); }

 private:
  static uint64_t mix(uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t slot_of(const PointKey& k) const {
    return std::size_t(mix(k.first ^ mix(k.second + 0x9E3779B97F4A7C15ull))) & mask_;
  }
  void rehash(std::size_t n) {
    slots_.assign(n, 0);
    mask_ = n - 1;
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      std::size_t s = slot_of(keys_[i]);
      while (slots_[s] != 0) s = (s + 1) & mask_;
      slots_[s] = i + 1;
    }
  }

  std::vector<PointKey> keys_;
  std::vector<std::size_t> slots_;  // 0: empty; else index + 1
  std::size_t mask_ = 0;
};

}  // namespace aisketch
