// The last state of a run that passed the guards, kept in memory so that a run that meets a
// broken state can still save the state before it (OUT/last_good.h5).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rodbed/case/case.hpp"
#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/io/checkpoint.hpp"

namespace rodbed {

class LastGoodState {
 public:
  // Keeps a copy of the present state (GAS null: a run without gas).
  void keep(const Case& c, const DemSystem& dem, const GasFields* gas, long long gas_steps);
  // Writes the kept state as a run's checkpoint (collective for a bed over processes: each
  // keeps its part, the root writes them gathered).
  void save(const std::string& path) const;
  [[nodiscard]] double time() const { return meta_.time; }

 private:
  ParticleStore particles_;
  std::vector<ContactRecord> contacts_;
  NeighbourReference neighbours_;
  std::optional<GasFields> gas_;
  CheckpointMeta meta_;
  const DemSystem* dem_ = nullptr;  // whose processes and cut the parts follow
  const Case* case_ = nullptr;      // whose text meta_ holds
};

}  // namespace rodbed
