#include "hycar/maps/drawing_text.h"

#include <iconv.h>

#include <cstdio>
#include <optional>

namespace hycar::maps {
namespace {

// Length of the well-formed UTF-8 sequence at s[i] (RFC 3629: no overlongs, no surrogates,
// nothing above U+10FFFF), or 0.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const auto cont = [&](std::size_t k) { return i + k < s.size() && (b(k) & 0xC0) == 0x80; };
  const unsigned c = b(0);
  if (c < 0x80)
    return 1;
  if (c >= 0xC2 && c <= 0xDF)
    return cont(1) ? 2 : 0;
  if (c >= 0xE0 && c <= 0xEF) {
    if (!cont(1) || !cont(2) || (c == 0xE0 && b(1) < 0xA0) || (c == 0xED && b(1) > 0x9F))
      return 0;
    return 3;
  }
  if (c >= 0xF0 && c <= 0xF4) {
    if (!cont(1) || !cont(2) || !cont(3) || (c == 0xF0 && b(1) < 0x90) ||
        (c == 0xF4 && b(1) > 0x8F))
      return 0;
    return 4;
  }
  return 0;
}

bool is_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    if (n == 0)
      return false;
    i += n;
  }
  return true;
}

std::string hex_escape(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", c);
  return buf;
}

// UTF-8 runs kept, other bytes and control characters escaped.
std::string escaped(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const std::size_t n = utf8_length(s, i);
    const auto c = static_cast<unsigned char>(s[i]);
    if (n == 0 || (n == 1 && (c < 0x20 || c == 0x7F))) {
      out += hex_escape(c);
      ++i;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::optional<std::string> decoded(std::string_view s, const std::string& from) {
  iconv_t cd = iconv_open("UTF-8", from.c_str());
  if (cd == reinterpret_cast<iconv_t>(-1))
    return std::nullopt;
  std::string in(s), out(4 * s.size() + 4, '\0');
  char* src = in.data();
  char* dst = out.data();
  std::size_t src_left = in.size(), dst_left = out.size();
  const std::size_t rc = iconv(cd, &src, &src_left, &dst, &dst_left);
  iconv_close(cd);
  if (rc == static_cast<std::size_t>(-1) || src_left != 0)
    return std::nullopt;
  out.resize(out.size() - dst_left);
  return out;
}

// DXF spells Windows code pages ANSI_<n> and DOS ones DOS<n>; iconv calls both CP<n>.
std::string iconv_name_of(const std::string& codepage) {
  for (const std::string prefix : {"ANSI_", "DOS"}) {
    if (codepage.size() > prefix.size() && codepage.compare(0, prefix.size(), prefix) == 0)
      return "CP" + codepage.substr(prefix.size());
  }
  return {};
}

}  // namespace

DrawingText::DrawingText(std::string codepage) : iconv_name_(iconv_name_of(codepage)) {}

std::string DrawingText::printable(std::string_view raw) const {
  if (is_utf8(raw))
    return escaped(raw);
  if (!iconv_name_.empty()) {
    if (auto text = decoded(raw, iconv_name_))
      return escaped(*text);
  }
  return escaped(raw);
}

}  // namespace hycar::maps
