// What the memory cap costs a model import (issue 14): each model sliced in this process
// (slice_model_unbounded) and in a child process under the cap (slice_model, what scenarios
// use), so that the difference is the fork, the address-space limit and the rings' trip back
// through the pipe. The assimp models come with Debian's assimp-testmodels.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "hycar/core/bounded_read.h"
#include "simrob3d/model_import.h"

namespace fs = std::filesystem;

namespace {

void bench_model(const fs::path& model) {
  REQUIRE(fs::exists(model));
  const simrob3d::ModelImportOptions options{.slice_height = 0.1};
  const std::string name = model.filename().string();
  BENCHMARK((name + ", in process").c_str()) {
    return simrob3d::slice_model_unbounded(model, options).size();
  };
  BENCHMARK((name + ", under the memory cap").c_str()) {
    return simrob3d::slice_model(model, options).size();
  };
}

}  // namespace

TEST_CASE("model import with and without the memory cap", "[bench][model]") {
  bench_model(fs::path(HYCAR_SOURCE_DIR) / "maps" / "trinity.3ds");
  const fs::path assimp = "/usr/share/assimp/models";
  for (const char* m :
       {"OFF/Wuson.off", "PLY/Wuson.ply", "STL/Spider_binary.stl", "OBJ/spider.obj"})
    bench_model(assimp / m);
}

TEST_CASE("model import refused by the memory cap: assimp's OutOfMemory.off", "[bench][model]") {
  const fs::path model = "/usr/share/assimp/models/invalid/OutOfMemory.off";
  REQUIRE(fs::exists(model));
  BENCHMARK("OutOfMemory.off, refused under the 1024 MiB cap") {
    try {
      simrob3d::slice_model(model, {});
    } catch (const std::exception& e) {
      return std::string(e.what()).size();
    }
    return std::size_t{0};
  };
}

TEST_CASE("the memory cap's fixed cost: a read that reads nothing", "[bench][model]") {
  BENCHMARK("fork, cap, empty answer, wait") {
    return hycar::read_within_memory_cap("none", {}, [] { return std::string(); }).size();
  };
}
