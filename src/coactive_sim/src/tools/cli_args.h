#pragma once
// Minimal "--key value" / "--flag" parsing shared by the coactive_sim command-line tools.

#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace coactive {
namespace sim {

class CliArgs {
 public:
  /// `flags` take no value, `options` take one; anything else is an error naming the argument.
  CliArgs(int argc, char** argv, const std::set<std::string>& flags, const std::set<std::string>& options) {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (flags.count(arg)) {
        values_[arg] = "1";
      } else if (options.count(arg)) {
        if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
        values_[arg] = argv[++i];
      } else {
        throw std::invalid_argument("unknown argument '" + arg + "'");
      }
    }
  }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  std::string get(const std::string& key, const std::string& fallback) const {
    const auto it = values_.find(key);
    return it == values_.end() ? fallback : it->second;
  }
  int getInt(const std::string& key, int fallback) const {
    if (!has(key)) return fallback;
    char* end = nullptr;
    const long v = std::strtol(values_.at(key).c_str(), &end, 10);
    if (end == nullptr || *end != '\0') throw std::invalid_argument(key + " must be an integer");
    return static_cast<int>(v);
  }
  static std::vector<std::string> list(const std::string& csv) {
    std::vector<std::string> out;
    std::string item;
    for (char c : csv + ",") {
      if (c == ',') {
        if (!item.empty()) out.push_back(item);
        item.clear();
      } else {
        item += c;
      }
    }
    return out;
  }

 private:
  std::map<std::string, std::string> values_;
};

}  // namespace sim
}  // namespace coactive
