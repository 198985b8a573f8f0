// Regression tests on what the fuzzers found in the MRPT readers (tests/fuzz/, tools/fuzz.sh):
// the inputs as fuzz_rawlog and fuzz_grid wrote them, read with the real, capped readers.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <string>

#include "hycar/core/input_error.h"
#include "hycar/localizer/rawlog_map.h"
#include "hycar/localizer/rawlog_reader.h"
#include "support/paths.h"

namespace {

using hycar::test::kFuzzDataDir;

template <class Read>
std::string refusal_of(Read&& read) {
  try {
    read();
  } catch (const hycar::InputError& e) {
    return e.what();
  }
  return "not refused";
}

}  // namespace

TEST_CASE("a rawlog declaring a 6 GB scan is refused by the memory cap, not by a crash",
          "[localizer][rawlog][fuzz]") {
  // MRPT allocates the scan with its aligned allocator, whose null it used unchecked.
  const auto file = kFuzzDataDir / "huge-scan.rawlog";
  CHECK(refusal_of([&] { (void)hycar::localizer::read_rawlog(file, {}); }) ==
        file.string() +
            ": reading it needs more than the memory cap of 1024 MiB set by [rawlog] "
            "max_memory_mib");
}

TEST_CASE("a rawlog declaring billions of actions is refused by the memory cap within seconds",
          "[localizer][rawlog][fuzz]") {
  const auto file = kFuzzDataDir / "many-actions.rawlog";
  const auto start = std::chrono::steady_clock::now();
  CHECK(refusal_of([&] { (void)hycar::localizer::read_rawlog(file, {}); }) ==
        file.string() +
            ": reading it needs more than the memory cap of 1024 MiB set by [rawlog] "
            "max_memory_mib");
  // Refused by the cap, not after reading for minutes: 2 s alone under ASan, 14 s when two ASan
  // halves and a compiler share 2 cores, so the bound is a minute.
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(60));
}

TEST_CASE("rawlogs on which MRPT reads through a null pointer are refused, not a crash",
          "[localizer][rawlog][fuzz]") {
  // MRPT 2.5 reads through a null pointer the file gives it: CActionRobotMovement2D::serializeFrom
  // on the first, CActionCollection::serializeFrom on the second, whose action list holds an
  // object of the abstract class CAction. Only the reader's child process dies, and the file is
  // refused by name.
  for (const char* name : {"null-pose-change.rawlog", "action-list-crash.rawlog"}) {
    const auto file = kFuzzDataDir / name;
    CHECK(refusal_of([&] { (void)hycar::localizer::read_rawlog(file, {}); }) ==
          file.string() +
              ": cannot be read: its reader was killed by signal 11 (Segmentation fault)");
  }
}

TEST_CASE("a simple map with a range of 1e37 m is refused before MRPT grows its grid",
          "[localizer][rawlog][fuzz]") {
  // MRPT grew the grid to the range and overflowed its cell count, writing past the grid.
  const auto file = kFuzzDataDir / "far-range.simplemap";
  const std::string refusal = refusal_of([&] {
    (void)hycar::localizer::load_rawlog_map(file, hycar::maps::MapsConfig::load({}), {});
  });
  CHECK_THAT(refusal,
             Catch::Matchers::StartsWith(file.string() + ": the simple map's observations span ") &&
                 Catch::Matchers::EndsWith(
                     "a grid needing more than the memory cap of 2048 MiB set by [grid] "
                     "max_memory_mib"));
}

TEST_CASE("a rawlog whose scan stores 9 in a bool is read as MRPT's writer meant it",
          "[localizer][rawlog][fuzz]") {
  // The reader loaded CObservation2DRangeScan::rightToLeft, which MRPT filled with the file's
  // byte 9: undefined (UBSan's finding in fuzz_rawlog). Now its byte is read, and the file is
  // refused further on, where it is corrupt. A Release build reads 9 as true either way; the
  // undefined load itself is what CI's UBSan run of this case reports (checked: with the load
  // put back, "load of value 9, which is not a valid value for type 'bool'" ends the run).
  const auto file = kFuzzDataDir / "bool-nine.rawlog";
  CHECK(refusal_of([&] { (void)hycar::localizer::read_rawlog(file, {}); }) ==
        file.string() +
            ": entry 3: the rawlog is cut short or corrupt here, after 1 complete steps (MRPT: "
            "Stored object has class 'mrpt::poses::CPose4D' which is not registered!); nothing "
            "was localized");
}

TEST_CASE("a simple map on which MRPT crashes converting a pose PDF is refused, not a crash",
          "[localizer][rawlog][fuzz]") {
  // MRPT 2.5's CSimpleMap::serializeFrom hands CPose3DPDF::createFrom2D a pose PDF of a class it
  // does not expect, and reads through a null pointer (fuzz_grid, this session); only the
  // reader's child process dies, and the file is refused by name.
  const auto file = kFuzzDataDir / "pose-pdf-crash.simplemap";
  CHECK(refusal_of([&] {
          (void)hycar::localizer::load_rawlog_map(file, hycar::maps::MapsConfig::load({}), {});
        }) == file.string() +
                  ": cannot be read: its reader was killed by signal 11 (Segmentation fault)");
}
