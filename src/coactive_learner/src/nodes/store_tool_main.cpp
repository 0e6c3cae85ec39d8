// coactive_store_tool: checks and repairs a learner weight store (usage in coactive_learner/store_tool.h).
#include <iostream>
#include <string>
#include <vector>

#include "coactive_learner/feature_layout.h"
#include "coactive_learner/store_tool.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return coactive::runStoreTool(args, {coactive::kObjectObjectDim, coactive::kEnvironmentDim}, std::cout, std::cerr);
}
