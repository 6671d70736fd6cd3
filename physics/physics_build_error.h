// The one error type of the builders for a description they refuse: the finding (dsl/dsl_check.h)
// names the entry (its SourceRef), the key it is about and related entries as notes, so that the
// programs report it at the key's source range, in hudlint as in hudsim (see the comment block of
// dsl/dsl_check.h for why the builders are the one implementation of these checks). what() is the
// finding as one line, "file:line:col: message", for callers that only print it.
#pragma once

#include <stdexcept>
#include <string>

#include "dsl/dsl_check.h"

namespace hudsim::physics {

class BuildError : public std::invalid_argument {
 public:
  explicit BuildError(dsl::BuildFinding finding);
  const dsl::BuildFinding& finding() const { return finding_; }

 private:
  dsl::BuildFinding finding_;
};

// A finding about one entry (and one of its keys).
BuildError build_error(const dsl::SourceRef& where, std::string key, std::string message, std::string code = "E041");

}  // namespace hudsim::physics
