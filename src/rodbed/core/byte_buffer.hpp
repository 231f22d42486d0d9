// A flat byte buffer of trivially copyable values, written and read in the same order: the
// message format for rods and contacts that move between processes (dem/rod_pack.hpp). Values
// are copied with memcpy, so the bytes are those of the host (all ranks of a run share it).
#pragma once

#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace rodbed {

class ByteBuffer {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "ByteBuffer holds trivially copyable values");
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &value, sizeof(T));
  }
  // The next value; throws std::out_of_range past the end (a message shorter than its reader).
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>, "ByteBuffer holds trivially copyable values");
    if (read_ + sizeof(T) > bytes_.size())
      throw std::out_of_range("ByteBuffer: read past the end of the message");
    T value;
    std::memcpy(&value, bytes_.data() + read_, sizeof(T));
    read_ += sizeof(T);
    return value;
  }
  [[nodiscard]] std::size_t size() const { return bytes_.size(); }
  [[nodiscard]] bool fully_read() const { return read_ == bytes_.size(); }
  [[nodiscard]] const std::byte* data() const { return bytes_.data(); }
  // Replaces the contents with N bytes from DATA (a received message) and rewinds the reader.
  void assign(const std::byte* data, std::size_t n) {
    bytes_.assign(data, data + n);
    read_ = 0;
  }
  void clear() {
    bytes_.clear();
    read_ = 0;
  }

 private:
  std::vector<std::byte> bytes_;
  std::size_t read_ = 0;
};

}  // namespace rodbed
