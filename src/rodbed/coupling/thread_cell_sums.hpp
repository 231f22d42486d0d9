// One thread's sums over the gas cells (the deposit's volumes and momenta, the coupler's
// reactions), kept between gas steps and cleared and added over the span of cells the thread's
// rods touched, not over the whole grid. The store is in cell order, so a thread's contiguous
// range of rods lies in one stretch of the bed: on the 24 x 6 x 240 grid, clearing and adding
// every thread's whole grid cost more than depositing the satellites, and more with each thread.
//
// Outside its span a thread's sums are +0. A cell total starts at +0 and a sum of +0 and
// anything is never -0, so adding +0 changes no bit: the totals are those of adding every
// thread's whole grid, on any number of threads.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace rodbed {

class CellSpan {
 public:
  // The span covers no cell.
  void reset() {
    lo_ = std::numeric_limits<std::size_t>::max();
    hi_ = 0;
  }
  void cover(std::uint32_t cell) {
    lo_ = std::min<std::size_t>(lo_, cell);
    hi_ = std::max<std::size_t>(hi_, std::size_t{cell} + 1);
  }
  void cover(const CellSpan& other) {
    lo_ = std::min(lo_, other.lo_);
    hi_ = std::max(hi_, other.hi_);
  }
  // The covered part [first, last) of the cells [c0, c1) (empty: first == last).
  [[nodiscard]] std::pair<std::size_t, std::size_t> within(std::size_t c0, std::size_t c1) const {
    const std::size_t first = std::max(c0, lo_);
    return {first, std::max(first, std::min(c1, hi_))};
  }

 private:
  std::size_t lo_ = std::numeric_limits<std::size_t>::max();
  std::size_t hi_ = 0;
};

// Thread P's share of adding the threads' sums into the cell totals, of PARTS threads: a
// contiguous part of the cells any thread covered (COVERED) to add, and a part of the others to
// set to zero, so that the threads share the adding evenly wherever the rods lie (a share of the
// whole grid would leave the threads whose cells hold no rods idle).
struct CellSumShare {
  std::pair<std::size_t, std::size_t> add;
  std::array<std::pair<std::size_t, std::size_t>, 2> zero;  // below and above the covered cells
};
inline CellSumShare cell_sum_share(std::size_t cells, const CellSpan& covered, int parts, int p) {
  const auto [lo, hi] = covered.within(0, cells);
  const auto np = static_cast<std::size_t>(parts), ip = static_cast<std::size_t>(p);
  const std::size_t added = hi - lo, others = cells - added;
  CellSumShare share;
  share.add = {lo + added * ip / np, lo + added * (ip + 1) / np};
  // the others numbered 0 .. others - 1: [0, lo) then [hi, cells)
  const std::size_t z0 = others * ip / np, z1 = others * (ip + 1) / np;
  share.zero[0] = {std::min(z0, lo), std::min(z1, lo)};
  share.zero[1] = {hi + std::max(z0, lo) - lo, hi + std::max(z1, lo) - lo};
  return share;
}

// Makes SUMS `cells` zeros: a new or resized array is filled whole, a kept one only over LAST,
// the span its values were added over since it was last cleared.
template <class T>
void clear_cell_sums(std::vector<T>& sums, std::size_t cells, const CellSpan& last, const T& zero) {
  if (sums.size() != cells) {
    sums.assign(cells, zero);
    return;
  }
  const auto [first, end] = last.within(0, cells);
  std::fill(sums.begin() + static_cast<std::ptrdiff_t>(first),
            sums.begin() + static_cast<std::ptrdiff_t>(end), zero);
}

// The cells covered by any of the first THREADS of PARTIALS (each with a CellSpan `span`).
template <class Partials>
CellSpan covered_by(const Partials& partials, int threads) {
  CellSpan covered;
  for (std::size_t q = 0; q < static_cast<std::size_t>(threads); ++q)
    covered.cover(partials[q].span);
  return covered;
}

// This thread's SHARE of TOTALS: zero where no thread added, and elsewhere the sum of the
// threads' FIELD(partials[q]) in thread order (deterministic; one thread gives its own sums).
template <class T, class Partials, class Field>
void add_thread_sums(std::vector<T>& totals, const CellSumShare& share, const Partials& partials,
                     int threads, const Field& field, const T& zero) {
  const auto at = [&](std::size_t c) { return totals.begin() + static_cast<std::ptrdiff_t>(c); };
  for (const auto& [z0, z1] : share.zero) std::fill(at(z0), at(z1), zero);
  std::fill(at(share.add.first), at(share.add.second), zero);
  for (std::size_t q = 0; q < static_cast<std::size_t>(threads); ++q) {
    const auto [first, end] = partials[q].span.within(share.add.first, share.add.second);
    const std::vector<T>& theirs = field(partials[q]);
    for (std::size_t c = first; c < end; ++c) totals[c] += theirs[c];
  }
}

}  // namespace rodbed
