#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

#include "cli_support.h"

namespace hycar::cli {

// `hycar plan`: one path from a start to a goal on a blueprint, with its picture.
struct PlanArgs {
  std::string map = "maps/trinity.dxf";
  std::string from;
  std::string to;
  std::optional<std::string> planner;
  bool compare = false;
  std::vector<std::string> blocks;  // "X0,Y0,X1,Y1" boxes put into the obstacle overlay
  std::string out;
  MapOptions map_options;
};

CLI::App* add_plan_command(CLI::App& app, PlanArgs& args);

// `hycar plan-batch`: the paper's planning experiment, every planner on every task.
struct PlanBatchArgs {
  std::string scenario;
  std::optional<int> repeat;
  std::string out;
};
CLI::App* add_plan_batch_command(CLI::App& app, PlanBatchArgs& args);
int run_plan_batch(const PlanBatchArgs& args);
// Exit status: 0 with a path, 3 when start and goal are valid but nothing joins them.
int run_plan(const PlanArgs& args);

}  // namespace hycar::cli
