#include "app/command_line.hpp"

#include <algorithm>

#include "core/errors.hpp"

namespace crater {

bool CommandLine::has(const std::string& flag) const {
  return std::find(flags.begin(), flags.end(), flag) != flags.end();
}

std::optional<std::string> CommandLine::value(const std::string& option) const {
  const auto it = values.find(option);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

CommandLine parseCommandLine(int argc, char** argv, int first, const std::vector<std::string>& valued,
                             const std::vector<std::string>& flags) {
  CommandLine line;
  auto listed = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (int k = first; k < argc; ++k) {
    std::string arg = argv[k];
    std::string inline_value;
    bool has_inline = false;
    if (arg.rfind("--", 0) == 0) {
      if (const auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--set", 0) != 0) {
        inline_value = arg.substr(eq + 1);
        arg = arg.substr(0, eq);
        has_inline = true;
      }
    }
    auto take = [&]() -> std::string {
      if (has_inline) return inline_value;
      if (k + 1 >= argc) throw InputError("option " + arg + " needs a value");
      return argv[++k];
    };
    if (arg == "--set") {
      line.sets.push_back(take());
    } else if (arg.rfind("--set=", 0) == 0) {
      line.sets.push_back(arg.substr(6));
    } else if (listed(valued, arg)) {
      line.values[arg] = take();
    } else if (listed(flags, arg)) {
      line.flags.push_back(arg);
    } else if (arg.size() > 1 && arg[0] == '-') {
      std::string allowed = "--set KEY=VALUE";
      for (const auto& v : valued) allowed += ", " + v + " VALUE";
      for (const auto& f : flags) allowed += ", " + f;
      throw InputError("unknown option '" + arg + "'; allowed: " + allowed);
    } else {
      line.positional.push_back(arg);
    }
  }
  return line;
}

}  // namespace crater
