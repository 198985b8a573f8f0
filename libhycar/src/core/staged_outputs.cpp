#include "hycar/core/staged_outputs.h"

#include <unistd.h>

#include <algorithm>
#include <string>

#include "hycar/core/output_error.h"

namespace hycar {
namespace fs = std::filesystem;

std::vector<fs::path> write_all_or_nothing(const fs::path& dir,
                                           const std::function<void(const fs::path&)>& write) {
  const fs::path staging = dir / (".hycar-staging-" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (ec) {
    throw OutputError({.file = dir.string()}, "cannot write output: " + ec.message());
  }
  auto discard = [&] {
    std::error_code ignored;
    fs::remove_all(staging, ignored);
  };
  std::vector<fs::path> staged;
  try {
    write(staging);
    for (const auto& entry : fs::directory_iterator(staging))
      staged.push_back(entry.path());
  } catch (...) {
    discard();
    throw;
  }
  std::sort(staged.begin(), staged.end());
  for (const auto& file : staged) {
    const fs::path target = dir / file.filename();
    if (fs::is_directory(target, ec)) {
      discard();
      throw OutputError({.file = target.string()},
                        "cannot write output: a directory is in the way");
    }
  }
  std::vector<fs::path> moved;
  for (const auto& file : staged) {
    const fs::path target = dir / file.filename();
    fs::rename(file, target, ec);
    if (ec) {
      const std::string why = ec.message();
      for (const auto& m : moved)
        fs::remove(m, ec);
      discard();
      throw OutputError({.file = target.string()}, "cannot write output: " + why);
    }
    moved.push_back(target);
  }
  discard();
  return moved;
}

}  // namespace hycar
