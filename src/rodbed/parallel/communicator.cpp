#include "rodbed/parallel/communicator.hpp"

namespace rodbed {

// One process: each reduction over the single contribution is that contribution.

double Communicator::sum(double local) const {
  return local;
}
std::size_t Communicator::sum(std::size_t local) const {
  return local;
}
Vec3 Communicator::sum(const Vec3& local) const {
  return local;
}
void Communicator::sum_in_place(std::span<double> /*values*/) const {}

double Communicator::max(double local) const {
  return local;
}
double Communicator::min(double local) const {
  return local;
}
bool Communicator::any(bool local) const {
  return local;
}
bool Communicator::all(bool local) const {
  return local;
}

std::optional<std::string> Communicator::first_message(
    const std::optional<std::string>& local) const {
  return local;
}

}  // namespace rodbed
