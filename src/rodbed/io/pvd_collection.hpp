// A ParaView collection (.pvd): the list of snapshot files of one kind with their times, which
// puts them on ParaView's time axis. Rewritten atomically after each added entry, so it is
// always complete while a run goes on.
#pragma once

#include <string>
#include <vector>

namespace rodbed {

struct PvdEntry {
  double time = 0;
  std::string file;  // as written in the collection: relative to the .pvd's folder
};

// The entries of the collection at PATH in file order. Throws InputError naming PATH when it
// is missing or not a collection.
[[nodiscard]] std::vector<PvdEntry> read_pvd(const std::string& path);

class PvdCollection {
 public:
  // Continues the collection at PATH when it exists (a restarted run), else starts empty.
  explicit PvdCollection(std::string path);
  // Adds an entry and rewrites the file.
  void add(double time, const std::string& file);
  // Drops entries later than TIME (a run restarted from a checkpoint at TIME), rewrites the
  // file and returns the dropped entries.
  std::vector<PvdEntry> discard_after(double time);
  [[nodiscard]] const std::vector<PvdEntry>& entries() const { return entries_; }
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  void rewrite() const;
  std::string path_;
  std::vector<PvdEntry> entries_;
};

}  // namespace rodbed
