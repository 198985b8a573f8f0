#include "hycar/core/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

#include "hycar/core/output_error.h"

namespace hycar {
namespace fs = std::filesystem;
namespace {

fs::path temporary_for(const fs::path& target) {
  std::string name = ".";
  name.append(target.stem().string());
  name.append(".tmp");
  name.append(std::to_string(::getpid()));
  name.append(target.extension().string());
  fs::path tmp = target;
  tmp.replace_filename(name);
  return tmp;
}

void fail_unwritable(const fs::path& target, const std::string& why) {
  throw OutputError({.file = target.string()}, "cannot write output: " + why);
}

void check_parent(const fs::path& target) {
  const fs::path parent = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    fail_unwritable(target, "directory does not exist");
  if (::access(parent.c_str(), W_OK) != 0)
    fail_unwritable(target, "directory is not writable");
}

void publish(const fs::path& tmp, const fs::path& target) {
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    fail_unwritable(target, why);
  }
}

}  // namespace

void write_atomically_via_path(const fs::path& target,
                               const std::function<void(const fs::path&)>& write) {
  check_parent(target);
  const fs::path tmp = temporary_for(target);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
  std::error_code ec;
  if (!fs::exists(tmp, ec))
    fail_unwritable(target, "the writer produced no file");
  publish(tmp, target);
}

void write_atomically(const fs::path& target, const std::function<void(std::ostream&)>& write) {
  write_atomically_via_path(target, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      fail_unwritable(target, "cannot create a temporary file beside it");
    write(out);
    out.close();
    // errno is the failed write's: the stream makes no more calls once it has failed.
    if (!out)
      fail_unwritable(target, std::string("write failed: ") + std::strerror(errno));
  });
}

void ensure_writable_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw OutputError({.file = dir.string()},
                      "cannot create output directory: " + (ec ? ec.message() : "not a directory"));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw OutputError({.file = dir.string()}, "output directory is not writable");
  }
}

bool accepts_new_files(const fs::path& dir) {
  const fs::path probe = dir / (".hycar-probe-" + std::to_string(::getpid()));
  bool ok = false;
  {
    std::ofstream out(probe, std::ios::binary | std::ios::trunc);
    ok = static_cast<bool>(out);
  }
  std::error_code ec;
  fs::remove(probe, ec);
  return ok;
}

void check_directory_creatable(const fs::path& dir) {
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  while (!existing.empty() && !fs::exists(existing, ec)) {
    if (existing == existing.parent_path())
      break;
    existing = existing.parent_path();
  }
  if (!fs::is_directory(existing, ec)) {
    throw OutputError({.file = dir.string()}, "cannot create output directory: " +
                                                  existing.string() + " is not a directory");
  }
  if (!accepts_new_files(existing)) {
    if (fs::equivalent(existing, dir, ec)) {
      throw OutputError({.file = dir.string()},
                        "output directory does not accept new files (not writable, or on a "
                        "read-only file system)");
    }
    throw OutputError({.file = dir.string()}, "cannot create output directory: " +
                                                  existing.string() + " does not accept new files");
  }
}

}  // namespace hycar
