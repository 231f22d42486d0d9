#include "rodbed/parallel/communicator.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>

#include <mpi.h>

namespace rodbed {

namespace {

int to_int(std::size_t n) {
  if (n > static_cast<std::size_t>(INT_MAX))
    throw RunError("a message between processes is larger than 2 GiB");
  return static_cast<int>(n);
}

}  // namespace

Communicator Communicator::world() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  Communicator c;
  if (initialised == 0 || finalised != 0) return c;
  MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  c.mpi_ = c.size_ > 1;
  return c;
}

std::vector<double> Communicator::all_gather(std::span<const double> local) const {
  std::vector<double> all(local.size() * static_cast<std::size_t>(size_));
  MPI_Allgather(local.data(), to_int(local.size()), MPI_DOUBLE, all.data(), to_int(local.size()),
                MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

// Floating-point sums: every rank's contribution gathered, then added in rank order, so the
// result is the same on every rank and in every run at this process count.
double Communicator::sum(double local) const {
  if (!mpi_) return local;
  const std::vector<double> all = all_gather({&local, 1});
  double s = 0;
  for (const double v : all) s += v;
  return s;
}
Vec3 Communicator::sum(const Vec3& local) const {
  if (!mpi_) return local;
  const std::vector<double> all = all_gather({local.data(), 3});
  Vec3 s = Vec3::Zero();
  for (std::size_t r = 0; r < static_cast<std::size_t>(size_); ++r)
    for (std::size_t a = 0; a < 3; ++a) s[static_cast<Eigen::Index>(a)] += all[3 * r + a];
  return s;
}
void Communicator::sum_in_place(std::span<double> values) const {
  if (!mpi_ || values.empty()) return;
  const std::vector<double> all = all_gather(values);
  const std::size_t n = values.size();
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0;
    for (std::size_t r = 0; r < static_cast<std::size_t>(size_); ++r) s += all[r * n + k];
    values[k] = s;
  }
}

std::size_t Communicator::sum(std::size_t local) const {
  if (!mpi_) return local;
  auto v = static_cast<unsigned long long>(local), out = 0ULL;
  MPI_Allreduce(&v, &out, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return static_cast<std::size_t>(out);
}
long long Communicator::sum(long long local) const {
  if (!mpi_) return local;
  long long out = 0;
  MPI_Allreduce(&local, &out, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return out;
}
long long Communicator::max(long long local) const {
  if (!mpi_) return local;
  long long out = 0;
  MPI_Allreduce(&local, &out, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

double Communicator::max(double local) const {
  if (!mpi_) return local;
  double out = 0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return out;
}
void Communicator::max_in_place(std::span<double> values) const {
  if (!mpi_ || values.empty()) return;
  MPI_Allreduce(MPI_IN_PLACE, values.data(), to_int(values.size()), MPI_DOUBLE, MPI_MAX,
                MPI_COMM_WORLD);
}

double Communicator::min(double local) const {
  if (!mpi_) return local;
  double out = 0;
  MPI_Allreduce(&local, &out, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return out;
}
bool Communicator::any(bool local) const {
  if (!mpi_) return local;
  int v = local ? 1 : 0, out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}
bool Communicator::all(bool local) const {
  if (!mpi_) return local;
  int v = local ? 1 : 0, out = 0;
  MPI_Allreduce(&v, &out, 1, MPI_INT, MPI_LAND, MPI_COMM_WORLD);
  return out != 0;
}

std::optional<std::string> Communicator::first_message(
    const std::optional<std::string>& local) const {
  if (!mpi_) return local;
  // The lowest rank with a message sends it to everyone.
  const int mine = local ? rank_ : size_;
  int first = size_;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (first == size_) return std::nullopt;
  long long n = rank_ == first ? static_cast<long long>(local->size()) : 0;
  MPI_Bcast(&n, 1, MPI_LONG_LONG, first, MPI_COMM_WORLD);
  std::string message(static_cast<std::size_t>(n), '\0');
  if (rank_ == first) message = *local;
  MPI_Bcast(message.data(), to_int(message.size()), MPI_CHAR, first, MPI_COMM_WORLD);
  return message;
}

std::vector<ByteBuffer> Communicator::exchange(std::span<const int> peers,
                                               std::span<const ByteBuffer> send) const {
  std::vector<ByteBuffer> received(peers.size());
  if (peers.empty()) return received;
  if (!mpi_) throw RunError("exchange with other processes in a run of one process");
  const std::size_t n = peers.size();
  std::vector<unsigned long long> send_size(n), recv_size(n);
  std::vector<MPI_Request> requests(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    send_size[k] = send[k].size();
    MPI_Irecv(&recv_size[k], 1, MPI_UNSIGNED_LONG_LONG, peers[k], 1, MPI_COMM_WORLD, &requests[k]);
    MPI_Isend(&send_size[k], 1, MPI_UNSIGNED_LONG_LONG, peers[k], 1, MPI_COMM_WORLD,
              &requests[n + k]);
  }
  MPI_Waitall(to_int(2 * n), requests.data(), MPI_STATUSES_IGNORE);
  std::vector<std::vector<std::byte>> bytes(n);
  for (std::size_t k = 0; k < n; ++k) {
    bytes[k].resize(recv_size[k]);
    MPI_Irecv(bytes[k].data(), to_int(bytes[k].size()), MPI_BYTE, peers[k], 2, MPI_COMM_WORLD,
              &requests[k]);
    MPI_Isend(send[k].data(), to_int(send[k].size()), MPI_BYTE, peers[k], 2, MPI_COMM_WORLD,
              &requests[n + k]);
  }
  MPI_Waitall(to_int(2 * n), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t k = 0; k < n; ++k) received[k].assign(bytes[k].data(), bytes[k].size());
  return received;
}

std::vector<ByteBuffer> Communicator::exchange(std::span<const int> peers,
                                               std::span<const ByteBuffer> send,
                                               std::span<const std::size_t> recv_bytes) const {
  std::vector<ByteBuffer> received(peers.size());
  if (peers.empty()) return received;
  if (!mpi_) throw RunError("exchange with other processes in a run of one process");
  const std::size_t n = peers.size();
  std::vector<MPI_Request> requests(2 * n);
  std::vector<std::vector<std::byte>> bytes(n);
  for (std::size_t k = 0; k < n; ++k) {
    bytes[k].resize(recv_bytes[k]);
    MPI_Irecv(bytes[k].data(), to_int(bytes[k].size()), MPI_BYTE, peers[k], 4, MPI_COMM_WORLD,
              &requests[k]);
    MPI_Isend(send[k].data(), to_int(send[k].size()), MPI_BYTE, peers[k], 4, MPI_COMM_WORLD,
              &requests[n + k]);
  }
  MPI_Waitall(to_int(2 * n), requests.data(), MPI_STATUSES_IGNORE);
  for (std::size_t k = 0; k < n; ++k) received[k].assign(bytes[k].data(), bytes[k].size());
  return received;
}

std::vector<ByteBuffer> Communicator::all_to_all(std::span<const ByteBuffer> send) const {
  const auto p = static_cast<std::size_t>(size_);
  if (send.size() != p) throw RunError("all_to_all needs one buffer per process");
  std::vector<ByteBuffer> received(p);
  if (!mpi_) {
    received[0].assign(send[0].data(), send[0].size());
    return received;
  }
  std::vector<int> send_count(p), recv_count(p), send_at(p), recv_at(p);
  std::size_t total_send = 0;
  for (std::size_t r = 0; r < p; ++r) {
    send_count[r] = to_int(send[r].size());
    send_at[r] = to_int(total_send);
    total_send += send[r].size();
  }
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::size_t total_recv = 0;
  for (std::size_t r = 0; r < p; ++r) {
    recv_at[r] = to_int(total_recv);
    total_recv += static_cast<std::size_t>(recv_count[r]);
  }
  std::vector<std::byte> out(total_send), in(total_recv);
  for (std::size_t r = 0; r < p; ++r)
    std::copy(send[r].data(), send[r].data() + send[r].size(), out.begin() + send_at[r]);
  MPI_Alltoallv(out.data(), send_count.data(), send_at.data(), MPI_BYTE, in.data(),
                recv_count.data(), recv_at.data(), MPI_BYTE, MPI_COMM_WORLD);
  for (std::size_t r = 0; r < p; ++r)
    received[r].assign(in.data() + recv_at[r], static_cast<std::size_t>(recv_count[r]));
  return received;
}

std::vector<ByteBuffer> Communicator::gather(const ByteBuffer& local) const {
  if (!mpi_) {
    std::vector<ByteBuffer> one(1);
    one[0].assign(local.data(), local.size());
    return one;
  }
  const auto p = static_cast<std::size_t>(size_);
  long long n = static_cast<long long>(local.size());
  std::vector<long long> sizes(p);
  MPI_Gather(&n, 1, MPI_LONG_LONG, sizes.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<ByteBuffer> all(is_root() ? p : 0);
  if (!is_root()) {
    MPI_Send(local.data(), to_int(local.size()), MPI_BYTE, 0, 3, MPI_COMM_WORLD);
    return all;
  }
  all[0].assign(local.data(), local.size());
  for (std::size_t r = 1; r < p; ++r) {
    std::vector<std::byte> bytes(static_cast<std::size_t>(sizes[r]));
    MPI_Recv(bytes.data(), to_int(bytes.size()), MPI_BYTE, static_cast<int>(r), 3, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    all[r].assign(bytes.data(), bytes.size());
  }
  return all;
}

void Communicator::broadcast(ByteBuffer& buffer) const {
  if (!mpi_) return;
  long long n = static_cast<long long>(buffer.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<std::byte> bytes(static_cast<std::size_t>(n));
  if (is_root()) std::copy(buffer.data(), buffer.data() + buffer.size(), bytes.begin());
  MPI_Bcast(bytes.data(), to_int(bytes.size()), MPI_BYTE, 0, MPI_COMM_WORLD);
  buffer.assign(bytes.data(), bytes.size());
}

void Communicator::rethrow_everywhere(const std::optional<std::string>& failure, int kind) const {
  int k = kind;
  if (mpi_) MPI_Bcast(&k, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (k == 0) return;
  ByteBuffer text;
  if (is_root() && failure)
    for (const char ch : *failure) text.put(ch);
  broadcast(text);
  std::string message;
  while (!text.fully_read()) message.push_back(text.get<char>());
  if (k == 1) throw InputError(message);
  if (k == 2) throw RunError(message);
  throw std::runtime_error(message);
}

void Communicator::barrier() const {
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace rodbed
