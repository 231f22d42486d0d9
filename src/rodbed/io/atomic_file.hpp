// Atomic file replacement: content goes to PATH.tmp, is flushed to disk, then renamed over PATH,
// so a reader (or a restart after a crash) sees either the old file or the new one, never half.
#pragma once

#include <string>
#include <string_view>

namespace rodbed {

// The temporary name a file is written under before it replaces PATH.
[[nodiscard]] std::string temporary_path_for(const std::string& path);

// Writes CONTENT to PATH atomically. Throws RunError naming the file on failure; PATH is then
// left as it was and the temporary is removed.
void write_file_atomically(const std::string& path, std::string_view content);

// Flushes an already written and closed temporary to disk and renames it over PATH. Throws
// RunError on failure (removing the temporary).
void commit_temporary_file(const std::string& temporary, const std::string& path);

// Creates DIR and its parents if missing; throws RunError naming DIR on failure.
void ensure_directory(const std::string& dir);

}  // namespace rodbed
