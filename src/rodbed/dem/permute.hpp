// Gathers an array into a new order: element k becomes the old element order[k]. Used to keep
// per-rod arrays in the neighbour list's cell order (DemSystem::step).
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace rodbed {

// The array keeps its storage (pointers into it, such as the DEM step's, stay valid).
template <class T>
void permute_by_gather(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> gathered;
  gathered.reserve(order.size());
  for (const std::uint32_t k : order) gathered.push_back(v[k]);
  std::copy(gathered.begin(), gathered.end(), v.begin());
}

[[nodiscard]] inline bool is_identity(const std::vector<std::uint32_t>& order) {
  for (std::size_t k = 0; k < order.size(); ++k)
    if (order[k] != k) return false;
  return true;
}

}  // namespace rodbed
