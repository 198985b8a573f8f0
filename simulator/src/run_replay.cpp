#include "simrob3d/run_replay.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "hycar/core/input_error.h"
#include "simrob3d/drawing_log.h"
#include "simrob3d/world_builder.h"

namespace simrob3d {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ','))
    cells.push_back(cell);
  if (!line.empty() && line.back() == ',')
    cells.emplace_back();
  return cells;
}

// The column of every reading: r<id>, or r<id>_<beam> for a laser, as RunRecorder names them.
std::string reading_column(const RangeSensorSpec& s, int beam) {
  std::string name = "r";
  name += std::to_string(s.id);
  if (s.kind == SR3_LASER) {
    name += '_';
    name += std::to_string(beam);
  }
  return name;
}

}  // namespace

RunReplay::RunReplay(Scenario scenario, const fs::path& run_dir)
    : scenario_(std::move(scenario)), sensors_(scenario_.sensors()) {
  const fs::path csv = run_dir / "cycles.csv";
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line))
    throw hycar::InputError({.file = csv.string()}, "cannot read the run's cycles");
  std::map<std::string, std::size_t> column;
  const auto header = split(line);
  for (std::size_t i = 0; i < header.size(); ++i)
    column[header[i]] = i;
  const auto need = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end())
      throw hycar::InputError({.file = csv.string()},
                              "no column " + name + ": not a run of this scenario");
    return it->second;
  };
  const std::size_t t = need("time"), x = need("true_x"), y = need("true_y"),
                    th = need("true_theta");
  std::vector<std::vector<std::size_t>> readings(sensors_.size());
  for (std::size_t s = 0; s < sensors_.size(); ++s) {
    for (int b = 0; b < sensors_[s].info().beams; ++b)
      readings[s].push_back(need(reading_column(sensors_[s], b)));
  }
  while (std::getline(in, line)) {
    const auto cells = split(line);
    if (cells.size() != header.size())
      throw hycar::InputError({.file = csv.string()}, "line " + std::to_string(cycles_.size() + 2) +
                                                          " has " + std::to_string(cells.size()) +
                                                          " cells, the header " +
                                                          std::to_string(header.size()));
    Cycle c{std::strtod(cells[t].c_str(), nullptr),
            {std::strtod(cells[x].c_str(), nullptr), std::strtod(cells[y].c_str(), nullptr),
             std::strtod(cells[th].c_str(), nullptr)},
            {}};
    for (std::size_t s = 0; s < sensors_.size(); ++s) {
      for (std::size_t b = 0; b < readings[s].size(); ++b) {
        const std::string& cell = cells[readings[s][b]];
        if (!cell.empty())
          c.readings.push_back(
              {sensors_[s].id, static_cast<int32_t>(b), std::strtod(cell.c_str(), nullptr)});
      }
    }
    cycles_.push_back(std::move(c));
  }
  if (cycles_.empty())
    throw hycar::InputError({.file = csv.string()}, "the run has no cycles");
  drawings_ = read_drawing_log(run_dir / "drawing.txt");
  map_ = std::make_unique<hycar::maps::Environment>(hycar::maps::Environment::build(
      scenario_.resolve(scenario_.world.map), scenario_.maps, false));
  restart();
}

const FrameDrawing& RunReplay::drawing(int cycle) const {
  static const FrameDrawing none;
  auto it = drawings_.upper_bound(cycle);
  return it == drawings_.begin() ? none : (--it)->second;
}

int RunReplay::cycle_at(double time) const {
  const auto it = std::lower_bound(cycles_.begin(), cycles_.end(), time,
                                   [](const Cycle& c, double t) { return c.time < t - 1e-9; });
  return it == cycles_.end() ? cycles() - 1 : static_cast<int>(it - cycles_.begin());
}

void RunReplay::restart() {
  world_ = std::make_unique<World>();
  build_world(*world_, scenario_, *map_);
  world_cycle_ = 0;
}

const World& RunReplay::world_at(int cycle) {
  cycle = std::clamp(cycle, 0, cycles() - 1);
  if (cycle < world_cycle_)
    restart();
  // The robot is carried along its recorded poses; the obstacles move as they did.
  for (; world_cycle_ < cycle; ++world_cycle_) {
    world_->move_robot(0, cycles_[static_cast<std::size_t>(world_cycle_)].truth);
    world_->step(Motion{}, scenario_.run.cycle_time);
  }
  world_->move_robot(0, cycles_[static_cast<std::size_t>(cycle)].truth);
  return *world_;
}

const CycleRecord& RunReplay::record(int cycle) {
  cycle = std::clamp(cycle, 0, cycles() - 1);
  const Cycle& c = cycles_[static_cast<std::size_t>(cycle)];
  frame_ = SR3_SensorFrame{};
  frame_.cycle = static_cast<uint64_t>(cycle);
  frame_.time = c.time;
  frame_.reading_count = static_cast<int32_t>(c.readings.size());
  frame_.readings = c.readings.data();
  record_ = CycleRecord{};
  record_.cycle = cycle;
  record_.truth = c.truth;
  record_.frame = &frame_;
  return record_;
}

}  // namespace simrob3d
