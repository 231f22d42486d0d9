// Thin RAII and error-checking helpers over the HDF5 C API: each handle closes itself, each
// failing call throws RunError naming the file and the object, and HDF5's own error printing is
// silenced while rodbed code runs (the message that matters is ours).
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace rodbed::h5 {

// Closes an hid_t with the right H5*close when it goes out of scope.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  void reset();
  // Closes now and reports failure (a file's close is where buffered data are written).
  [[nodiscard]] bool close();
  [[nodiscard]] hid_t get() const { return id_; }
  [[nodiscard]] bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Turns HDF5's automatic error stack printing off for the lifetime of the object.
class QuietErrors {
 public:
  QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors();

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// A file open for writing or reading; all helpers below name FILE in their errors.
struct File {
  std::string name;
  Handle handle;
};

[[nodiscard]] File create_file(const std::string& path);  // truncates
// A file built in memory only (HDF5's core driver, no backing store), NAME for messages: HDF5
// then never writes to disk, rodbed writes its image (file_image) with its own error checks.
[[nodiscard]] File create_in_memory(const std::string& name);
// The bytes of a file made by create_in_memory, as they would be on disk.
[[nodiscard]] std::string file_image(const File& f);
[[nodiscard]] File open_file_read(const std::string& path);
[[nodiscard]] Handle create_group(const File& f, const std::string& path);
[[nodiscard]] bool exists(const File& f, const std::string& path);

// Datasets of shape {rows} (COLUMNS == 1) or {rows, COLUMNS}, bit-exact for doubles.
void write(const File& f, const std::string& path, const std::vector<double>& v,
           std::size_t columns = 1);
void write(const File& f, const std::string& path, const std::vector<std::int64_t>& v,
           std::size_t columns = 1);
void write(const File& f, const std::string& path, const std::vector<std::int32_t>& v,
           std::size_t columns = 1);
void write_strings(const File& f, const std::string& path, const std::vector<std::string>& v);
void write_string(const File& f, const std::string& path, const std::string& s);
void write_scalar(const File& f, const std::string& path, double x);
void write_scalar(const File& f, const std::string& path, std::int64_t x);

// Readers check the stored rank and column count; COLUMNS == 1 means a 1-D dataset.
[[nodiscard]] std::vector<double> read_doubles(const File& f, const std::string& path,
                                               std::size_t columns = 1);
[[nodiscard]] std::vector<std::int64_t> read_int64(const File& f, const std::string& path,
                                                   std::size_t columns = 1);
[[nodiscard]] std::vector<std::int32_t> read_int32(const File& f, const std::string& path,
                                                   std::size_t columns = 1);
[[nodiscard]] std::vector<std::string> read_strings(const File& f, const std::string& path);
[[nodiscard]] std::string read_string(const File& f, const std::string& path);
[[nodiscard]] double read_scalar_double(const File& f, const std::string& path);
[[nodiscard]] std::int64_t read_scalar_int64(const File& f, const std::string& path);

// Names of the members of group PATH, in HDF5's (alphabetical) order.
[[nodiscard]] std::vector<std::string> member_names(const File& f, const std::string& path);

}  // namespace rodbed::h5
