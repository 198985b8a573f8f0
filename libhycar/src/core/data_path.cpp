#include "hycar/core/data_path.h"

#include "hycar/core/version.h"

namespace hycar {

std::filesystem::path resolve_data_path(const std::filesystem::path& base_dir,
                                        const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute())
    return p;
  std::error_code ec;
  const auto beside = base_dir / p;
  if (std::filesystem::exists(beside, ec))
    return beside;
  if (std::filesystem::exists(p, ec))
    return p;
  return std::filesystem::path(kDataDir) / p;
}

}  // namespace hycar
