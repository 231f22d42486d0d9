#include "rodbed/io/hdf5_handles.hpp"

#include "rodbed/core/error.hpp"

namespace rodbed::h5 {

namespace {

[[noreturn]] void fail(const File& f, const std::string& object, const std::string& what) {
  throw RunError("HDF5 file " + f.name + ": " + object + ": " + what);
}

hid_t check(hid_t id, const File& f, const std::string& object, const char* what) {
  if (id < 0) fail(f, object, what);
  return id;
}

void check(herr_t rc, const File& f, const std::string& object, const char* what, int) {
  if (rc < 0) fail(f, object, what);
}

template <class T>
void write_array(const File& f, const std::string& path, const std::vector<T>& v,
                 std::size_t columns, hid_t file_type, hid_t memory_type) {
  if (columns == 0 || v.size() % columns != 0)
    fail(f, path, "array size is not a whole number of rows");
  const hsize_t dims[2] = {static_cast<hsize_t>(v.size() / columns), static_cast<hsize_t>(columns)};
  const Handle space(check(H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr), f, path,
                           "cannot create dataspace"),
                     H5Sclose);
  const Handle set(check(H5Dcreate2(f.handle.get(), path.c_str(), file_type, space.get(),
                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         f, path, "cannot create dataset"),
                   H5Dclose);
  if (!v.empty()) {
    check(H5Dwrite(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), f, path,
          "cannot write dataset", 0);
  }
}

Handle open_dataset(const File& f, const std::string& path) {
  if (!exists(f, path)) fail(f, path, "missing (not a complete rodbed checkpoint?)");
  return {
      check(H5Dopen2(f.handle.get(), path.c_str(), H5P_DEFAULT), f, path, "cannot open dataset"),
      H5Dclose};
}

template <class T>
std::vector<T> read_array(const File& f, const std::string& path, std::size_t columns,
                          hid_t memory_type, H5T_class_t expected_class, bool scalar = false) {
  const Handle set = open_dataset(f, path);
  const Handle type(check(H5Dget_type(set.get()), f, path, "cannot read type"), H5Tclose);
  if (H5Tget_class(type.get()) != expected_class || H5Tget_size(type.get()) != sizeof(T)) {
    fail(f, path, "has an unexpected element type");
  }
  const Handle space(check(H5Dget_space(set.get()), f, path, "cannot read shape"), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {1, 1};
  if (scalar) {
    if (rank != 0) fail(f, path, "is not a scalar");
  } else if (rank != (columns == 1 ? 1 : 2) ||
             H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
             (columns > 1 && dims[1] != columns)) {
    fail(f, path, "has an unexpected shape");
  }
  std::vector<T> out(static_cast<std::size_t>(dims[0]) * columns);
  if (!out.empty()) {
    check(H5Dread(set.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), f, path,
          "cannot read dataset", 0);
  }
  return out;
}

Handle vlen_string_type(const File& f, const std::string& path) {
  Handle type(check(H5Tcopy(H5T_C_S1), f, path, "cannot make string type"), H5Tclose);
  check(H5Tset_size(type.get(), H5T_VARIABLE), f, path, "cannot make string type", 0);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), f, path, "cannot make string type", 0);
  return type;
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Handle::reset() {
  (void)close();
}

bool Handle::close() {
  if (id_ < 0) return true;
  const herr_t rc = closer_(id_);
  id_ = H5I_INVALID_HID;
  return rc >= 0;
}

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() {
  H5Eset_auto2(H5E_DEFAULT, func_, data_);
}

File create_file(const std::string& path) {
  File f{path, {}};
  f.handle = Handle(check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), f, "/",
                          "cannot create the file"),
                    H5Fclose);
  return f;
}

File create_in_memory(const std::string& name) {
  File f{name, {}};
  const Handle access(check(H5Pcreate(H5P_FILE_ACCESS), f, "/", "cannot make a property list"),
                      H5Pclose);
  constexpr std::size_t kGrowth = std::size_t{1} << 20;  // bytes the image grows by
  check(H5Pset_fapl_core(access.get(), kGrowth, 0), f, "/", "cannot select the memory driver", 0);
  f.handle = Handle(check(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access.get()), f, "/",
                          "cannot create the file in memory"),
                    H5Fclose);
  return f;
}

std::string file_image(const File& f) {
  check(H5Fflush(f.handle.get(), H5F_SCOPE_GLOBAL), f, "/", "cannot flush", 0);
  const ssize_t size = H5Fget_file_image(f.handle.get(), nullptr, 0);
  if (size < 0) fail(f, "/", "cannot read the file image");
  std::string image(static_cast<std::size_t>(size), '\0');
  if (H5Fget_file_image(f.handle.get(), image.data(), image.size()) != size)
    fail(f, "/", "cannot read the file image");
  return image;
}

File open_file_read(const std::string& path) {
  File f{path, {}};
  f.handle = Handle(
      check(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), f, "/", "cannot open the file"),
      H5Fclose);
  return f;
}

Handle create_group(const File& f, const std::string& path) {
  return {check(H5Gcreate2(f.handle.get(), path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), f,
                path, "cannot create group"),
          H5Gclose};
}

bool exists(const File& f, const std::string& path) {
  // Check each level, as H5Lexists requires the parents to exist.
  std::size_t pos = 0;
  while (pos != std::string::npos) {
    pos = path.find('/', pos + 1);
    const std::string prefix = path.substr(0, pos);
    if (prefix.empty() || prefix == "/") continue;
    if (H5Lexists(f.handle.get(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return true;
}

void write(const File& f, const std::string& path, const std::vector<double>& v,
           std::size_t columns) {
  write_array(f, path, v, columns, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}
void write(const File& f, const std::string& path, const std::vector<std::int64_t>& v,
           std::size_t columns) {
  write_array(f, path, v, columns, H5T_STD_I64LE, H5T_NATIVE_INT64);
}
void write(const File& f, const std::string& path, const std::vector<std::int32_t>& v,
           std::size_t columns) {
  write_array(f, path, v, columns, H5T_STD_I32LE, H5T_NATIVE_INT32);
}

void write_strings(const File& f, const std::string& path, const std::vector<std::string>& v) {
  const Handle type = vlen_string_type(f, path);
  const hsize_t dims[1] = {static_cast<hsize_t>(v.size())};
  const Handle space(check(H5Screate_simple(1, dims, nullptr), f, path, "cannot create dataspace"),
                     H5Sclose);
  const Handle set(check(H5Dcreate2(f.handle.get(), path.c_str(), type.get(), space.get(),
                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         f, path, "cannot create dataset"),
                   H5Dclose);
  std::vector<const char*> pointers;
  pointers.reserve(v.size());
  for (const auto& s : v) pointers.push_back(s.c_str());
  if (!v.empty()) {
    check(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), f, path,
          "cannot write dataset", 0);
  }
}

void write_string(const File& f, const std::string& path, const std::string& s) {
  const Handle type = vlen_string_type(f, path);
  const Handle space(check(H5Screate(H5S_SCALAR), f, path, "cannot create dataspace"), H5Sclose);
  const Handle set(check(H5Dcreate2(f.handle.get(), path.c_str(), type.get(), space.get(),
                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         f, path, "cannot create dataset"),
                   H5Dclose);
  const char* pointer = s.c_str();
  check(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &pointer), f, path,
        "cannot write dataset", 0);
}

void write_scalar(const File& f, const std::string& path, double x) {
  const Handle space(check(H5Screate(H5S_SCALAR), f, path, "cannot create dataspace"), H5Sclose);
  const Handle set(check(H5Dcreate2(f.handle.get(), path.c_str(), H5T_IEEE_F64LE, space.get(),
                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         f, path, "cannot create dataset"),
                   H5Dclose);
  check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &x), f, path,
        "cannot write dataset", 0);
}

void write_scalar(const File& f, const std::string& path, std::int64_t x) {
  const Handle space(check(H5Screate(H5S_SCALAR), f, path, "cannot create dataspace"), H5Sclose);
  const Handle set(check(H5Dcreate2(f.handle.get(), path.c_str(), H5T_STD_I64LE, space.get(),
                                    H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                         f, path, "cannot create dataset"),
                   H5Dclose);
  check(H5Dwrite(set.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &x), f, path,
        "cannot write dataset", 0);
}

std::vector<double> read_doubles(const File& f, const std::string& path, std::size_t columns) {
  return read_array<double>(f, path, columns, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}
std::vector<std::int64_t> read_int64(const File& f, const std::string& path, std::size_t columns) {
  return read_array<std::int64_t>(f, path, columns, H5T_NATIVE_INT64, H5T_INTEGER);
}
std::vector<std::int32_t> read_int32(const File& f, const std::string& path, std::size_t columns) {
  return read_array<std::int32_t>(f, path, columns, H5T_NATIVE_INT32, H5T_INTEGER);
}

std::vector<std::string> read_strings(const File& f, const std::string& path) {
  const Handle set = open_dataset(f, path);
  const Handle space(check(H5Dget_space(set.get()), f, path, "cannot read shape"), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) fail(f, path, "cannot read shape");
  const Handle type = vlen_string_type(f, path);
  std::vector<char*> pointers(static_cast<std::size_t>(n), nullptr);
  std::vector<std::string> out;
  if (n == 0) return out;
  check(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, pointers.data()), f, path,
        "cannot read strings", 0);
  for (char* p : pointers) out.emplace_back(p != nullptr ? p : "");
  (void)H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, pointers.data());
  return out;
}

std::string read_string(const File& f, const std::string& path) {
  auto v = read_strings(f, path);
  if (v.size() != 1) fail(f, path, "is not a single string");
  return v[0];
}

double read_scalar_double(const File& f, const std::string& path) {
  const auto v = read_array<double>(f, path, 1, H5T_NATIVE_DOUBLE, H5T_FLOAT, true);
  if (v.size() != 1) fail(f, path, "is not a single number");
  return v[0];
}

std::int64_t read_scalar_int64(const File& f, const std::string& path) {
  const auto v = read_array<std::int64_t>(f, path, 1, H5T_NATIVE_INT64, H5T_INTEGER, true);
  if (v.size() != 1) fail(f, path, "is not a single integer");
  return v[0];
}

std::vector<std::string> member_names(const File& f, const std::string& path) {
  const Handle group(
      check(H5Gopen2(f.handle.get(), path.c_str(), H5P_DEFAULT), f, path, "cannot open group"),
      H5Gclose);
  H5G_info_t info;
  check(H5Gget_info(group.get(), &info), f, path, "cannot read group", 0);
  std::vector<std::string> out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr,
                                           0, H5P_DEFAULT);
    if (len < 0) fail(f, path, "cannot list members");
    std::string name(static_cast<std::size_t>(len), '\0');
    (void)H5Lget_name_by_idx(group.get(), ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(),
                             static_cast<std::size_t>(len) + 1, H5P_DEFAULT);
    out.push_back(name);
  }
  return out;
}

}  // namespace rodbed::h5
