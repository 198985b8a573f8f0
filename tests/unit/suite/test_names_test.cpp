// ctest runs each test case by its name (catch_discover_tests). CMake reads a ';' in a name as a
// list separator and splits the case into entries whose filters match nothing; Catch2 2.13 then
// exits 0 ("No tests ran"), so ten cases passed in every ctest run without running at all.
#include <catch2/catch.hpp>

#include <string>

TEST_CASE("test suite: no test case name holds a semicolon, which ctest would split", "[suite]") {
  int checked = 0;
  for (const Catch::TestCase& t : Catch::getRegistryHub().getTestCaseRegistry().getAllTests()) {
    INFO(t.name);
    CHECK(t.name.find(';') == std::string::npos);
    ++checked;
  }
  CHECK(checked > 400);
}
