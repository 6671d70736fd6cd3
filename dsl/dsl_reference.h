// The language reference (dsl/REFERENCE.md), generated from the schema tables, the unit table
// and the diagnostic codes. Regenerate with `cmake --build build --target dsl_reference`; the
// test Reference.UpToDate fails when the file is stale.
#pragma once

#include <string>

namespace hudsim::dsl {

std::string generate_reference();

}  // namespace hudsim::dsl
