// A trainee's progress over attempts: the table `hudsim progress` prints and the plot of score
// (and sand delivered) over attempts it draws (the paper's Fig. 10a shows improvement over attempts).
#pragma once

#include <string>
#include <vector>

#include "tools/results/results_db.h"

namespace hudsim::results {

// One line per attempt: number, start time, scenario, outcome, score, passed, sand, fuel, roll, duration.
std::string progress_table(const std::vector<RunRecord>& runs);

// PNG bytes of the score of each attempt (and the pass mark reached or not), drawn with OpenCV.
std::vector<unsigned char> progress_plot_png(const std::string& trainee, const std::vector<RunRecord>& runs);

}  // namespace hudsim::results
