#include "rodbed/parallel/block.hpp"

#include <cstddef>

namespace rodbed {

bool SpatialBlock::contains(const Vec3& x) const {
  for (int a = 0; a < 3; ++a) {
    if (x[a] < lo[a]) return false;
    if (at_upper_face[static_cast<std::size_t>(a)] ? x[a] > hi[a] : x[a] >= hi[a]) return false;
  }
  return true;
}

}  // namespace rodbed
