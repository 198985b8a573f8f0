#pragma once

#include <deque>
#include <set>

#include "hycar/maps/topo_map.h"

namespace hycar::test {

// Whether every region is reached from region 0 over the edges `usable` accepts.
template <class Usable>
bool all_reached(const maps::TopoMap& t, Usable usable) {
  std::set<int> seen{0};
  std::deque<int> queue{0};
  while (!queue.empty()) {
    const int r = queue.front();
    queue.pop_front();
    for (const auto& e : t.edges()) {
      const int other = e.from == r ? e.to : e.to == r ? e.from : -1;
      if (other >= 0 && usable(e) && seen.insert(other).second)
        queue.push_back(other);
    }
  }
  return seen.size() == t.regions().size();
}

}  // namespace hycar::test
