#pragma once
// Integer voxel coordinates packed into one 64-bit key, and a small open-addressing
// key -> index table (linear probing, no deletion; rebuild to remove). std::unordered_map costs
// 20-50 ns per lookup, which at 8-27 lookups per query point would exceed the whole per-scan budget.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace winta::est {

// 21 bits per axis, offset so that voxel indices in [-2^20, 2^20) map to non-negative fields.
inline std::uint64_t pack_voxel_key(int ix, int iy, int iz) {
  constexpr std::int64_t kOff = std::int64_t{1} << 20;
  constexpr std::uint64_t kMask = (std::uint64_t{1} << 21) - 1;
  return ((static_cast<std::uint64_t>(ix + kOff) & kMask) << 42) |
         ((static_cast<std::uint64_t>(iy + kOff) & kMask) << 21) |
         (static_cast<std::uint64_t>(iz + kOff) & kMask);
}

inline Eigen::Vector3i voxel_index(const Eigen::Vector3f& p, float inv_voxel) {
  return {static_cast<int>(std::floor(p.x() * inv_voxel)), static_cast<int>(std::floor(p.y() * inv_voxel)),
          static_cast<int>(std::floor(p.z() * inv_voxel))};
}

// Open-addressing key -> value table with linear probing. Key and value share one 16-byte slot,
// so a probe touches one cache line (the map's index is megabytes: with keys and values in two
// arrays every lookup missed twice). The load factor stays <= 0.5: the table grows itself.
// clear() forgets the keys in O(keys), not O(capacity), so one table can be reused per scan.
class FlatKeyIndex {
 public:
  static constexpr std::int32_t kEmpty = -1;

  // Capacity for `expected` keys at load <= 0.5; forgets all keys.
  void reset(std::size_t expected) {
    std::size_t cap = 16;
    while (cap < 2 * expected) cap <<= 1;
    slots_.assign(cap, Slot{});
    used_.clear();
    mask_ = cap - 1;
  }
  // Forgets all keys, keeping the capacity.
  void clear() {
    for (std::uint32_t i : used_) slots_[i].value = kEmpty;
    used_.clear();
  }
  std::size_t size() const { return used_.size(); }
  std::size_t capacity() const { return slots_.size(); }

  // Value stored for key, or kEmpty.
  std::int32_t find(std::uint64_t key) const {
    if (slots_.empty()) return kEmpty;
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.value == kEmpty) return kEmpty;
      if (s.key == key) return s.value;
    }
  }
  // Hints the cache to fetch key's first slot (for a lookup a little later).
  void prefetch(std::uint64_t key) const {
    if (!slots_.empty()) __builtin_prefetch(&slots_[slot(key)]);
  }
  // Value for key; inserts `value_if_new` when absent.
  std::int32_t find_or_insert(std::uint64_t key, std::int32_t value_if_new, bool* inserted) {
    if (2 * (used_.size() + 1) > slots_.size()) grow();
    for (std::size_t i = slot(key);; i = (i + 1) & mask_) {
      Slot& s = slots_[i];
      if (s.value == kEmpty) {
        s.key = key;
        s.value = value_if_new;
        used_.push_back(static_cast<std::uint32_t>(i));
        *inserted = true;
        return value_if_new;
      }
      if (s.key == key) {
        *inserted = false;
        return s.value;
      }
    }
  }

 private:
  struct alignas(16) Slot {
    std::uint64_t key = 0;
    std::int32_t value = kEmpty;
  };
  // MurmurHash3's 64-bit finalizer: every key bit reaches the low (slot) bits. A single
  // multiply-xorshift left the low bits blind to most of the y field, so the voxels of a flat,
  // street-like scene collided into long probe chains (the downsampler spent half its time probing).
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdull;
    key ^= key >> 33;
    key *= 0xc4ceb9fe1a85ec53ull;
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & mask_;
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    const std::vector<std::uint32_t> old_used = used_;
    reset(std::max<std::size_t>(16, old.size()));  // doubles: reset sizes for 2x the argument
    bool inserted = false;
    for (std::uint32_t i : old_used) find_or_insert(old[i].key, old[i].value, &inserted);
  }
  std::vector<Slot> slots_;
  std::vector<std::uint32_t> used_;  // occupied slot positions, in insertion order
  std::size_t mask_ = 0;
};

}  // namespace winta::est
