// Issue 19's large input: a machine of `n` bodies joined in a chain by revolute joints (20,000
// bodies are 2.9 MB and about 840,000 tokens, mostly short names, numbers and punctuation).
#pragma once

#include <string>

#include <fmt/format.h>

namespace hudsim::bench {

inline std::string chain_machine(int n) {
  std::string text = "hudsim 1 machine\nmachine \"chain\" {\n  mechanism {\n";
  for (int i = 0; i < n; ++i) text += fmt::format("    body b{} {{ mass = 1 kg inertia = (1, 1, 1) kg m^2 }}\n", i);
  for (int i = 0; i < n; ++i)
    text += fmt::format("    joint j{} revolute {{ parent = {}  child = b{}  parent_at = (0.1, 0, 0) m }}\n", i,
                        i == 0 ? std::string("ground") : fmt::format("b{}", i - 1), i);
  text += "  }\n}\n";
  return text;
}

}  // namespace hudsim::bench
