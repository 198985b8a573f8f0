#pragma once

#include <string>
#include <string_view>

namespace hycar::maps {

// Layer names, block names and texts from a DXF file as valid, printable UTF-8. Files before
// AutoCAD 2007 store them in the code page $DWGCODEPAGE names (ANSI_1252 for Western Europe,
// ANSI_932 Shift-JIS for Japan), and files in the wild often mislabel it; yet messages, the
// effective config and the JSON outputs need UTF-8 (nlohmann::json refuses anything else).
class DrawingText {
 public:
  // codepage is the $DWGCODEPAGE value, empty when the file has none.
  explicit DrawingText(std::string codepage);

  // Valid UTF-8 passes through unchanged (R2007+ files, and ASCII everywhere). Anything else is
  // decoded from the declared code page when iconv knows it and the bytes fit; failing that,
  // each byte that is not UTF-8 is written as \xNN, so that nothing is lost or guessed.
  // Control characters become \xNN as well: one name stays on one line.
  std::string printable(std::string_view raw) const;

 private:
  std::string iconv_name_;  // "CP1252" for ANSI_1252, empty when there is none to use
};

}  // namespace hycar::maps
