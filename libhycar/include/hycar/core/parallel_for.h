#pragma once

#include <functional>

namespace hycar {

// Runs fn(0) .. fn(count - 1) on `jobs` threads (at least one, at most count), each taking the
// next index as it becomes free, so that uneven items (a run that times out beside quick ones)
// keep every thread busy. Returns when all are done. The first exception an item throws is
// rethrown here, once every thread has stopped; the other items still run.
void parallel_for(int count, int jobs, const std::function<void(int)>& fn);

}  // namespace hycar
