#include "hycar/maps/dxf_framing.h"

#include <fstream>
#include <string>
#include <vector>

#include "hycar/core/input_error.h"

namespace hycar::maps {

void check_dxf_framing(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw InputError({.file = file}, "file does not exist");
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError({.file = file}, "is a directory, not a DXF file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError({.file = file}, "file cannot be read");
  std::string head(22, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("AutoCAD Binary DXF", 0) == 0) {
    throw InputError({.file = file}, "binary DXF is not supported; save the drawing as ASCII DXF");
  }
  in.clear();
  in.seekg(0);
  std::vector<std::string> pairs;  // code and value of the first pair, then the last pair
  std::string code, value, last_code, last_value;
  int line_no = 0, first_line = 0;
  bool first = true;
  while (std::getline(in, code)) {
    ++line_no;
    auto trim = [](std::string& s) {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
    };
    trim(code);
    if (first && code.empty())
      continue;
    if (!std::getline(in, value)) {
      value = "";
    } else {
      ++line_no;
    }
    trim(value);
    if (first) {
      if (code == "999")
        continue;  // leading comments are allowed
      first = false;
      first_line = line_no - 1;
      if (code != "0" || value != "SECTION") {
        throw InputError({.file = file, .line = first_line},
                         "not a DXF file (expected group '0' / 'SECTION', found '" +
                             code.substr(0, 20) + "' / '" + value.substr(0, 20) + "')");
      }
    }
    if (!code.empty()) {
      last_code = code;
      last_value = value;
    }
  }
  if (first)
    throw InputError({.file = file}, "file is empty");
  if (last_code != "0" || last_value != "EOF") {
    throw InputError({.file = file, .line = line_no},
                     "truncated DXF: the file ends without the '0' / 'EOF' marker");
  }
}

}  // namespace hycar::maps
