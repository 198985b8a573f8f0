#pragma once

#include <map>
#include <string>
#include <vector>

namespace hycar::experiment {

// A batch of localization runs as one row of the paper's Table 1, in Markdown: per metric the
// mean ± standard deviation over the runs it applies to, and how many runs converged. `values`
// holds each loc_* metric of LocalizationScore per finished run; `runs` is how many finished.
std::string localization_report(const std::string& scenario,
                                const std::map<std::string, std::vector<double>>& values, int runs);

}  // namespace hycar::experiment
