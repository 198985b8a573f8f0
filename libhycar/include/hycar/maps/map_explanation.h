#pragma once

#include <string>
#include <vector>

namespace hycar::maps {

struct Environment;
struct MapsConfig;

// What a conversion inferred and found, for `--explain`: one line per item (units and where
// they came from, each layer's role and why, how walls were read, rooms, regions and doors).
std::vector<std::string> explain(const Environment& env, const MapsConfig& config);

// One line per layer whose role was inferred from its name or content; none when the patterns
// decided every layer. What a user needs to see before trusting, or correcting, the guess.
std::vector<std::string> inferred_layer_lines(const Environment& env);

}  // namespace hycar::maps
