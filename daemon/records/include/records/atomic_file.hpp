// Writing a file so that a reader (or a crash) never sees half of it: the content goes to a
// temporary file in the same directory, is fsync'ed, renamed over the final name (atomic on
// POSIX file systems), and the directory is fsync'ed so the rename itself survives a power cut.
// A crash mid-write leaves only a "*.tmp" file, which removeTemporaries() clears at start-up.
// Lifecycle side (blocking I/O): never call it from the control loop.
#pragma once

#include <string>

namespace graspd::records {

// Throws std::system_error naming the path on any failure (the final file is then untouched).
void writeFileAtomically(const std::string& directory, const std::string& name, const std::string& content);

// Removes the temporaries an interrupted writeFileAtomically left in `directory`; returns how many.
int removeTemporaries(const std::string& directory);

}  // namespace graspd::records
