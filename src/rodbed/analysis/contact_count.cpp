#include "rodbed/analysis/contact_count.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "rodbed/dem/neighbour_list.hpp"

namespace rodbed::analysis {

namespace {

// The rods' geometry as a store the neighbour list can read: the view's shape table, or one
// shape per distinct size for a frame (which stores sizes per rod). IDs are view indices.
ParticleStore geometry_store(const RodView& rods) {
  ParticleStore ps;
  const std::size_t n = rods.size();
  ps.reserve(n);
  std::vector<std::int32_t> shape(n, 0);
  if (rods.diameter_per_rod.empty()) {
    ps.shapes.assign(rods.shapes.begin(), rods.shapes.end());
    std::copy(rods.shape.begin(), rods.shape.end(), shape.begin());
  } else {
    std::map<std::pair<double, double>, std::int32_t> by_size;
    for (std::size_t i = 0; i < n; ++i) {
      const std::pair size{rods.diameter(i), rods.total_length(i)};
      auto [it, added] = by_size.try_emplace(size, static_cast<std::int32_t>(ps.shapes.size()));
      if (added) ps.shapes.push_back(RodShape::make("", size.first, size.second, 0.0));
      shape[i] = it->second;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Quat q = rods.orientation.empty() ? Quat::FromTwoVectors(Vec3::UnitY(), rods.axis[i])
                                            : rods.orientation[i];
    ps.add(static_cast<std::int64_t>(i), shape[i], rods.position[i], q);
    ps.axis[i] = rods.axis[i];  // the view's axis as it is, not one recomputed from q
  }
  return ps;
}

}  // namespace

std::vector<RodPair> touching_pairs(const RodView& rods) {
  std::vector<RodPair> pairs;
  if (rods.size() == 0) return pairs;
  const ParticleStore ps = geometry_store(rods);
  NeighbourList list;
  list.build(ps, {}, 0.0, 1, {});
  pairs.reserve(list.partner.size());
  for (std::size_t a = 0; a + 1 < list.begin.size(); ++a) {
    for (std::uint32_t k = list.begin[a]; k < list.begin[a + 1]; ++k) {
      const std::uint32_t i = list.order[a], j = list.order[list.partner[k]];
      pairs.push_back({std::min(i, j), std::max(i, j)});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const RodPair& x, const RodPair& y) {
    return x.i < y.i || (x.i == y.i && x.j < y.j);
  });
  return pairs;
}

std::vector<std::int32_t> count_contacts(const RodView& rods) {
  std::vector<std::int32_t> cn(rods.size(), 0);
  for (const RodPair& p : touching_pairs(rods)) {
    ++cn[p.i];
    ++cn[p.j];
  }
  return cn;
}

}  // namespace rodbed::analysis
