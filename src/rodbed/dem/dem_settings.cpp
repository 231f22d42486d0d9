#include "rodbed/dem/dem_settings.hpp"

namespace rodbed {

DemSettings DemSettings::from_case(const Case& c) {
  DemSettings s;
  s.walls = make_walls(c);
  for (const auto& p : c.particles)
    s.shapes.push_back(RodShape::make(p.name, p.diameter, p.length, p.density));
  s.contact = c.contact;
  s.gravity = c.gravity;
  s.skin = c.neighbour.skin;
  s.rebalance_above = c.neighbour.rebalance_above;
  s.threads = c.threads;
  return s;
}

}  // namespace rodbed
