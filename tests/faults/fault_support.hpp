// Shared pieces of the fault-injection tests: a small bed that runs in a fraction of a second,
// a good checkpoint of it, and ways to damage a checkpoint one dataset at a time.
#pragma once

#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::faults {

namespace fs = std::filesystem;

// A new empty folder, its name unique to this process (ctest runs tests side by side).
inline fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() /
               ("rodbed_faults_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// 40 rods in a narrow box with gas and coupling on: they fall onto the floor within the test's
// few milliseconds, so the state has rod and wall contacts, gas flow and fluid forces.
inline const char* kSmallBedYaml = R"(name: faults_bed
domain: {size: [0.012, 0.008, 0.06]}
particles: [{count: 40, diameter: 1.5e-3, length: 4.5e-3, density: 1395}]
gas: {cells: [3, 2, 15], inlet_velocity: 1.2}
time: {dem_step: 5.0e-6, gas_step: 1.0e-4, end: 0.004, average_start: 0.0}
output: {snapshots: false, checkpoint_interval: 0.002, timeseries_interval: 0.0005}
packing: {insert_solids_fraction: 0.2, insert_velocity: 0.3, dem_step: 5.0e-6, max_time: 0.5}
threads: 1
)";

inline Case small_bed_case() {
  return load_case_from_string(kSmallBedYaml, "faults_bed.yaml");
}

// Runs the rodbed program; returns its exit status (-1 if it did not exit normally, e.g. a
// signal) and its stderr in ERR.
inline int run_rodbed(const std::string& args, std::string& err, const fs::path& scratch) {
  const fs::path err_file = scratch / "stderr.txt";
  const std::string cmd = std::string(RODBED_BINARY) + " " + args + " > " +
                          (scratch / "stdout.txt").string() + " 2> " + err_file.string();
  const int rc = std::system(cmd.c_str());
  err = read_text(err_file);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

template <class T>
hid_t native_type();
template <>
inline hid_t native_type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
inline hid_t native_type<std::int64_t>() {
  return H5T_NATIVE_INT64;
}
template <>
inline hid_t native_type<std::int32_t>() {
  return H5T_NATIVE_INT32;
}

// Overwrites element INDEX (counting every number of the dataset, rows first) of DATASET in
// FILE with VALUE, through the HDF5 API: the file stays a valid HDF5 file, only that value
// changes.
template <class T>
void patch_dataset(const std::string& file, const std::string& dataset, std::size_t index,
                   T value) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("cannot open " + file);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("no dataset " + dataset);
  const hid_t space = H5Dget_space(d);
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  v.at(index) = value;
  H5Dwrite(d, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
}

template <class T>
std::vector<T> read_dataset(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  std::vector<T> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(d, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

inline void delete_dataset(const std::string& file, const std::string& dataset) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, dataset.c_str(), H5P_DEFAULT);
  H5Fclose(f);
}

}  // namespace rodbed::faults
