// DIR/batch.html: one self-contained page (inline CSS and JS, inline SVG; nothing to download) with
// the pass/fail counts, the table of runs (click a column's head to sort by it) and, for each swept
// value path, the batch's metric (batch file key `metric`, default score) against the swept value
// (against the run number when nothing is swept).
#pragma once

#include <string>

#include "tools/batch/batch_gather.h"

namespace hudsim::tools::batch {

std::string batch_page(const Gatherer& g);
// Writes batch_page() to DIR/batch.html (through a temporary file); false after saying why.
bool write_batch_page(const Gatherer& g);

// The metric of a run's record (NaN when it has none).
double metric_of(const results::RunRecord& r, const std::string& metric);

}  // namespace hudsim::tools::batch
