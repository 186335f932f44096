#include "estimator/lio/voxel_hash_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace winta::est {

namespace {
// Bit pattern of a float and back (std::bit_cast is C++20; the project is C++17).
std::uint32_t float_bits(float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}
float bits_float(std::uint32_t u) {
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}
}  // namespace

VoxelHashMap::VoxelHashMap(const VoxelMapOptions& options)
    : opt_(options),
      inv_voxel_(static_cast<float>(1.0 / options.voxel_m)),
      min_spacing2_(static_cast<float>(options.min_point_spacing_m * options.min_point_spacing_m)),
      cap_(options.max_points_per_voxel) {
  if (!(options.voxel_m > 0) || cap_ < 1 || cap_ > 255) {
    throw std::runtime_error("VoxelHashMap: voxel_m must be > 0 and max_points_per_voxel in [1, 255]");
  }
  index_.reset(1024);
}

std::size_t VoxelHashMap::num_points() const {
  std::size_t n = 0;
  for (std::uint8_t c : counts_) n += c;
  return n;
}

void VoxelHashMap::rebuild_index() {
  index_.reset(std::max<std::size_t>(1024, keys_.size()));
  bool inserted = false;
  for (std::size_t i = 0; i < keys_.size(); ++i) index_.find_or_insert(keys_[i], static_cast<std::int32_t>(i), &inserted);
}

void VoxelHashMap::insert(const std::vector<Eigen::Vector3f>& points) {
  for (const Eigen::Vector3f& p : points) {
    const Eigen::Vector3i v = voxel_index(p, inv_voxel_);
    const std::uint64_t key = pack_voxel_key(v.x(), v.y(), v.z());
    bool inserted = false;
    const std::int32_t slot = index_.find_or_insert(key, static_cast<std::int32_t>(keys_.size()), &inserted);
    if (inserted) {
      keys_.push_back(key);
      coords_.push_back(v);
      counts_.push_back(0);
      planes_.emplace_back();
      fitted_count_.push_back(0);
      points_.resize(points_.size() + static_cast<std::size_t>(cap_));
    }
    std::uint8_t& count = counts_[static_cast<std::size_t>(slot)];
    if (count >= cap_) continue;
    Eigen::Vector3f* block = &points_[static_cast<std::size_t>(slot) * static_cast<std::size_t>(cap_)];
    bool too_close = false;
    for (int j = 0; j < count && !too_close; ++j) too_close = (block[j] - p).squaredNorm() < min_spacing2_;
    if (too_close) continue;
    block[count++] = p;
  }
}

void VoxelHashMap::remove_far(const Eigen::Vector3f& centre, float radius_m) {
  const float r2 = radius_m * radius_m;
  const float voxel = 1.0f / inv_voxel_;
  std::size_t w = 0;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    const Eigen::Vector3f c = (coords_[i].cast<float>() + Eigen::Vector3f::Constant(0.5f)) * voxel;
    if ((c - centre).squaredNorm() > r2) continue;
    if (w != i) {
      keys_[w] = keys_[i];
      coords_[w] = coords_[i];
      counts_[w] = counts_[i];
      planes_[w] = planes_[i];
      fitted_count_[w] = fitted_count_[i];
      std::copy_n(&points_[i * static_cast<std::size_t>(cap_)], cap_, &points_[w * static_cast<std::size_t>(cap_)]);
    }
    ++w;
  }
  keys_.resize(w);
  coords_.resize(w);
  counts_.resize(w);
  planes_.resize(w);
  fitted_count_.resize(w);
  points_.resize(w * static_cast<std::size_t>(cap_));
  rebuild_index();
}

const Plane* VoxelHashMap::voxel_plane(const Eigen::Vector3f& q) const {
  const Eigen::Vector3i v = voxel_index(q, inv_voxel_);
  const std::int32_t found = index_.find(pack_voxel_key(v.x(), v.y(), v.z()));
  if (found == FlatKeyIndex::kEmpty) return nullptr;
  const auto slot = static_cast<std::size_t>(found);
  const std::uint8_t count = counts_[slot];
  if (count < opt_.plane_min_points) return nullptr;
  if (fitted_count_[slot] != count) {
    planes_[slot] = fit_plane(&points_[slot * static_cast<std::size_t>(cap_)], count, opt_.plane_threshold_m,
                              opt_.plane_min_extent_m);
    fitted_count_[slot] = count;
  }
  return planes_[slot].valid ? &planes_[slot] : nullptr;
}

void VoxelHashMap::knn(const Eigen::Vector3f& q, int k, std::vector<Eigen::Vector3f>* out,
                       std::vector<float>* out_d2) const {
  k = std::clamp(k, 1, 16);
  // The k best so far as sorted 64-bit keys: the bits of d2 (non-negative floats order like their
  // bit patterns) above (visit number << 8 | index in the voxel), so ties keep visiting order.
  // Inserting with conditional moves only (a merge step per rank) replaced an insertion sort
  // whose data-dependent branches mispredicted on most candidates; the neighbours found, their
  // order and ties are exactly those of that insertion sort.
  constexpr std::uint64_t kNone = ~std::uint64_t{0};
  std::array<std::uint64_t, 16> best;
  best.fill(kNone);
  std::array<std::int32_t, 27> visited_slot{};
  std::uint64_t n_visited = 0;
  // d2 of the current k-th best; NaN (never >=) while fewer than k points were seen.
  auto worst_d2 = [&] { return bits_float(static_cast<std::uint32_t>(best[static_cast<std::size_t>(k - 1)] >> 32)); };
  const Eigen::Vector3f s = q * inv_voxel_;
  const Eigen::Vector3i v(static_cast<int>(std::floor(s.x())), static_cast<int>(std::floor(s.y())),
                          static_cast<int>(std::floor(s.z())));

  // Visits one neighbour voxel unless it cannot hold a point nearer than the current k-th best
  // (box_d2 = squared distance from q to the voxel's box): the nearest voxels are visited first,
  // so most far voxels are skipped without touching their points.
  auto visit = [&](int dx, int dy, int dz, float box_d2) {
    if (box_d2 >= worst_d2()) return;
    const std::int32_t slot = index_.find(pack_voxel_key(v.x() + dx, v.y() + dy, v.z() + dz));
    if (slot == FlatKeyIndex::kEmpty) return;
    const int count = counts_[static_cast<std::size_t>(slot)];
    const Eigen::Vector3f* block = &points_[static_cast<std::size_t>(slot) * static_cast<std::size_t>(cap_)];
    const std::uint64_t tag = n_visited << 8;
    visited_slot[static_cast<std::size_t>(n_visited++)] = slot;
    for (int j = 0; j < count; ++j) {
      const float d2 = (block[j] - q).squaredNorm();
      const std::uint64_t key = (static_cast<std::uint64_t>(float_bits(d2)) << 32) | tag |
                                static_cast<std::uint64_t>(j);
      if (key >= best[static_cast<std::size_t>(k - 1)]) continue;  // not among the k best
      // new[i] = old[i-1] if it is above key, else min(old[i], key)
      for (int i = k - 1; i > 0; --i) {
        const std::uint64_t prev = best[static_cast<std::size_t>(i - 1)];
        const std::uint64_t cur = best[static_cast<std::size_t>(i)];
        best[static_cast<std::size_t>(i)] = prev > key ? prev : (cur < key ? cur : key);
      }
      best[0] = best[0] < key ? best[0] : key;
    }
  };
  // Fractional position of q inside its voxel, in voxel units [0, 1).
  const Eigen::Vector3f f = s - v.cast<float>();
  const float voxel2 = 1.0f / (inv_voxel_ * inv_voxel_);
  // Squared distance from q to the neighbour voxel at offset (dx, dy, dz), dx etc. in {-1, 0, 1}.
  auto box_d2 = [&](int dx, int dy, int dz) {
    auto axis = [](int d, float fr) { return d < 0 ? fr * fr : (d > 0 ? (1.0f - fr) * (1.0f - fr) : 0.0f); };
    return (axis(dx, f.x()) + axis(dy, f.y()) + axis(dz, f.z())) * voxel2;
  };

  switch (opt_.neighbours) {
    case NeighbourVoxels::Centre7: {
      visit(0, 0, 0, 0.0f);
      const int off[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (const auto& o : off) visit(o[0], o[1], o[2], box_d2(o[0], o[1], o[2]));
      break;
    }
    case NeighbourVoxels::Octant8: {
      // step towards the nearer face on each axis; visit the 7 others in order of box distance
      const int sx = (f.x() < 0.5f) ? -1 : 1;
      const int sy = (f.y() < 0.5f) ? -1 : 1;
      const int sz = (f.z() < 0.5f) ? -1 : 1;
      visit(0, 0, 0, 0.0f);
      std::array<std::pair<float, int>, 7> order;
      for (int m = 1; m < 8; ++m) {
        const int a = m & 1, b = (m >> 1) & 1, c = (m >> 2) & 1;
        order[static_cast<std::size_t>(m - 1)] = {box_d2(a * sx, b * sy, c * sz), m};
      }
      std::sort(order.begin(), order.end());
      for (const auto& [d2, m] : order) visit((m & 1) * sx, ((m >> 1) & 1) * sy, ((m >> 2) & 1) * sz, d2);
      break;
    }
    case NeighbourVoxels::Full27: {
      visit(0, 0, 0, 0.0f);
      std::array<std::pair<float, int>, 26> order;
      std::size_t n = 0;
      for (int m = 0; m < 27; ++m) {
        if (m == 13) continue;  // the centre voxel
        order[n++] = {box_d2(m % 3 - 1, (m / 3) % 3 - 1, m / 9 - 1), m};
      }
      std::sort(order.begin(), order.end());
      for (const auto& [d2, m] : order) visit(m % 3 - 1, (m / 3) % 3 - 1, m / 9 - 1, d2);
      break;
    }
  }
  out->clear();
  out_d2->clear();
  for (int i = 0; i < k && best[static_cast<std::size_t>(i)] != kNone; ++i) {
    const std::uint64_t key = best[static_cast<std::size_t>(i)];
    const std::size_t slot = static_cast<std::size_t>(visited_slot[static_cast<std::size_t>((key >> 8) & 0xFFFFFFu)]);
    out->push_back(points_[slot * static_cast<std::size_t>(cap_) + static_cast<std::size_t>(key & 0xFFu)]);
    out_d2->push_back(bits_float(static_cast<std::uint32_t>(key >> 32)));
  }
}

}  // namespace winta::est
