#include "hycar/maps/drawing_text.h"

#include <catch2/catch.hpp>

using hycar::maps::DrawingText;

TEST_CASE("drawing text passes UTF-8 and decodes the declared code page", "[maps][dxf][text]") {
  const DrawingText none("");
  CHECK(none.printable("A-WALL") == "A-WALL");
  CHECK(none.printable("T\xC3\xBCr") == "T\xC3\xBCr");      // Tür in UTF-8
  CHECK(none.printable("\xE5\xA3\x81") == "\xE5\xA3\x81");  // 壁 in UTF-8
  CHECK(DrawingText("ANSI_1252").printable("T\xFCr") == "T\xC3\xBCr");
  CHECK(DrawingText("ANSI_932").printable("\x95\xC7") == "\xE5\xA3\x81");
  // UTF-8 wins over the code page: R2007+ files are UTF-8 whatever they declare.
  CHECK(DrawingText("ANSI_1252").printable("T\xC3\xBCr") == "T\xC3\xBCr");
}

TEST_CASE("drawing text escapes what it cannot decode", "[maps][dxf][text]") {
  CHECK(DrawingText("").printable("T\xFCr") == "T\\xFCr");
  CHECK(DrawingText("").printable("\x95\xC7") == "\\x95\\xC7");
  // Shift-JIS mislabelled as Western: 0x81 has no CP1252 character, so nothing is made up.
  CHECK(DrawingText("ANSI_1252").printable("\x81\x40") == "\\x81@");
  CHECK(DrawingText("NO_SUCH_PAGE").printable("T\xFCr") == "T\\xFCr");
  // A cut-off sequence, an overlong one and a control character.
  CHECK(DrawingText("").printable("a\xE5\xA3") == "a\\xE5\\xA3");
  CHECK(DrawingText("").printable("\xC0\xAF") == "\\xC0\\xAF");
  CHECK(DrawingText("").printable("a\nb") == "a\\x0Ab");
}
