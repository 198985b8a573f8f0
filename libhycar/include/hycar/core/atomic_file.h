#pragma once

#include <filesystem>
#include <functional>
#include <ostream>

namespace hycar {

// Writes a file so that readers never see half of it: the content goes to a temporary name in
// the same directory and is renamed over the target only once it is complete. An unwritable
// target throws OutputError (an InputError) naming the path; a failure midway removes the
// temporary.
void write_atomically(const std::filesystem::path& target,
                      const std::function<void(std::ostream&)>& write);

// For writers that insist on a file name of their own (OpenCV, MRPT's gzip stream): they write
// to the temporary path handed to `write`, which keeps the target's extension so that
// format-by-extension writers still pick the right codec.
void write_atomically_via_path(const std::filesystem::path& target,
                               const std::function<void(const std::filesystem::path&)>& write);

// Whether a file can really be created in `dir` (tried, then removed): permission bits alone
// say nothing about read-only mounts or pseudo file systems such as /proc.
bool accepts_new_files(const std::filesystem::path& dir);

// Creates a directory for outputs (and its parents); throws OutputError naming it when that is
// impossible or it is not writable.
void ensure_writable_directory(const std::filesystem::path& dir);

// Checks, without creating anything, that ensure_writable_directory(dir) will succeed, so that a
// long job fails before it starts and a failed job leaves no empty directory behind.
void check_directory_creatable(const std::filesystem::path& dir);

}  // namespace hycar
