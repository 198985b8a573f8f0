#include "hycar/config/config_file.h"

#include <mrpt/config/CConfigFileMemory.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "hycar/config/nearest_name.h"

namespace hycar::config {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos)
    return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

bool iequals(const std::string& a, const std::string& b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

std::string read_file(const std::filesystem::path& path, const InputLocation& from) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(from, "configuration file " + path.string() + " does not exist");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(from, "configuration path " + path.string() + " is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(from, "configuration file " + path.string() + " cannot be read");
  // At most kMaxBytes, so that "@include /dev/zero" (or a scenario path that names a device) is
  // refused at once instead of read until memory runs out; a pipe still works.
  constexpr std::size_t kMaxBytes = 16 << 20;
  std::string text;
  char chunk[65536];
  while (text.size() <= kMaxBytes && in.read(chunk, sizeof chunk).gcount() > 0)
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBytes)
    throw InputError(from, "configuration file " + path.string() +
                               " holds more than 16 MiB, more than any configuration (a device?)");
  if (in.bad())
    throw InputError(from, "configuration file " + path.string() + " cannot be read");
  return text;
}

bool is_include(const std::string& line) {
  return line.rfind("@include", 0) == 0 && line.size() > 8 &&
         std::isspace(static_cast<unsigned char>(line[8]));
}

}  // namespace

// Shared defaults come in through "@include FILE" (relative to the including file), which
// MRPT's own preprocessor lacks; every line remembers where it came from for error messages.
void ConfigFile::expand(const std::string& text, const std::string& file,
                        const std::filesystem::path& base, int depth) {
  std::istringstream in(text);
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    const std::string t = trim(line);
    if (!is_include(t)) {
      lines_.push_back({line, file, number});
      continue;
    }
    const InputLocation here{.file = file, .line = number};
    if (depth >= 16)
      throw InputError(here, "@include nests deeper than 16 files (a cycle?)");
    std::filesystem::path target = trim(t.substr(8));
    if (target.is_relative())
      target = base / target;
    expand(read_file(target, here), target.string(), target.parent_path(), depth + 1);
  }
}

ConfigFile::ConfigFile()
    : ini_(std::make_shared<mrpt::config::CConfigFileMemory>(std::string{})),
      name_("<built-in defaults>") {}

ConfigFile ConfigFile::load(const std::filesystem::path& path) {
  const std::string text = read_file(path, {.file = path.string()});
  return parse(text, path.string(), path.parent_path());
}

ConfigFile ConfigFile::from_text(const std::string& text, const std::string& name) {
  return parse(text, name, std::filesystem::current_path());
}

ConfigFile ConfigFile::parse(const std::string& text, const std::string& name,
                             const std::filesystem::path& base) {
  ConfigFile f;
  f.name_ = name;
  f.expand(text, name, base, 0);
  f.check_lines();
  std::string expanded;
  for (const auto& l : f.lines_)
    expanded.append(l.text).push_back('\n');
  try {
    f.ini_ = std::make_shared<mrpt::config::CConfigFileMemory>(expanded);
  } catch (const std::exception& e) {
    // MRPT's preprocessor reports "Line N: what" inside a banner and a call stack; keep the
    // one line that matters.
    std::string message = e.what();
    std::size_t line = 0;
    std::istringstream lines(message);
    for (std::string l; std::getline(lines, l);) {
      if (l.rfind("Line ", 0) == 0 && l.find(':') != std::string::npos) {
        line = static_cast<std::size_t>(std::atoi(l.c_str() + 5));
        message = trim(l.substr(l.find(':') + 1));
        break;
      }
    }
    if (line == 0)
      message = message.substr(0, message.find('\n'));
    throw InputError(f.location(line), "cannot read INI: " + message);
  }
  return f;
}

InputLocation ConfigFile::location(std::size_t expanded_line) const {
  if (expanded_line == 0 || expanded_line > lines_.size())
    return {.file = name_};
  const SourceLine& l = lines_[expanded_line - 1];
  return {.file = l.file, .line = l.line};
}

// MRPT skips lines it cannot read; a typo such as "resolution: 0.05" must not vanish silently.
void ConfigFile::check_lines() const {
  bool continued = false;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const std::string line = trim(lines_[i].text);
    const bool was_continued = continued;
    continued = !line.empty() && line.back() == '\\';
    if (line.empty() || was_continued)
      continue;
    const char c = line.front();
    if (c == ';' || c == '#' || c == '@' || line.rfind("//", 0) == 0)
      continue;
    if (c == '[') {
      const auto close = line.find(']');
      const std::string rest = close == std::string::npos ? "x" : trim(line.substr(close + 1));
      if (rest.empty() || rest.front() == ';' || rest.front() == '#')
        continue;
    } else {
      const auto eq = line.find('=');
      if (eq != std::string::npos && !trim(line.substr(0, eq)).empty())
        continue;
    }
    throw InputError(location(i + 1), "expected 'key = value', a [section] or a comment, found '" +
                                          line.substr(0, 40) + "'");
  }
}

std::vector<std::string> ConfigFile::sections() const {
  std::vector<std::string> s;
  ini_->getAllSections(s);
  return s;
}

std::vector<std::string> ConfigFile::keys(const std::string& section) const {
  std::vector<std::string> k;
  ini_->getAllKeys(section, k);
  return k;
}

std::optional<std::string> ConfigFile::value(const std::string& section,
                                             const std::string& key) const {
  if (!ini_->keyExists(section, key))
    return std::nullopt;
  return trim(ini_->read_string(section, key, ""));
}

// The line MRPT takes the value from: the last occurrence of the key in its section.
int ConfigFile::line_of(const std::string& section, const std::string& key) const {
  bool in_section = section.empty();  // keys above the first header belong to section ""
  int found = 0;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const std::string line = trim(lines_[i].text);
    if (!line.empty() && line.front() == '[' && line.find(']') != std::string::npos) {
      in_section = iequals(trim(line.substr(1, line.find(']') - 1)), section);
      if (in_section && key.empty())
        return static_cast<int>(i) + 1;
      continue;
    }
    if (!in_section || key.empty())
      continue;
    const auto eq = line.find('=');
    if (eq != std::string::npos && iequals(trim(line.substr(0, eq)), key)) {
      found = static_cast<int>(i) + 1;
    }
  }
  return found;
}

InputLocation ConfigFile::where(const std::string& section, const std::string& key) const {
  InputLocation at = location(static_cast<std::size_t>(line_of(section, key)));
  at.section = section;
  at.key = key;
  return at;
}

void ConfigFile::fail(const std::string& section, const std::string& key,
                      const std::string& problem) const {
  throw InputError(where(section, key), problem);
}

void ConfigFile::check_sections(const std::vector<std::string>& known) const {
  for (const auto& s : sections()) {
    if (s.empty()) {
      const auto stray = keys(s);
      fail("", stray.empty() ? std::string{} : stray.front(),
           "key stands before any [section] header");
    }
    const bool ok = std::any_of(known.begin(), known.end(),
                                [&](const std::string& k) { return iequals(k, s); });
    if (ok)
      continue;
    const std::string hint = nearest_name(s, known);
    fail(s, {}, "unknown section" + (hint.empty() ? "" : " (did you mean [" + hint + "]?)"));
  }
}

}  // namespace hycar::config
