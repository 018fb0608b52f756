// Parsing of the options every subcommand shares (INTERFACES.md): positional arguments,
// --set KEY=VALUE (many), --out DIR, --quiet, and flags of each subcommand.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace crater {

struct CommandLine {
  std::vector<std::string> positional;
  std::vector<std::string> sets;            ///< KEY=VALUE of every --set, in order
  std::map<std::string, std::string> values;  ///< --out DIR, --port P, ...
  std::vector<std::string> flags;           ///< --quiet, --resume, ...

  bool has(const std::string& flag) const;
  std::optional<std::string> value(const std::string& option) const;
};

/// Parses argv[first..]; `valued` lists the options that take a value (besides --set),
/// `flags` those that do not. Throws InputError for anything else.
CommandLine parseCommandLine(int argc, char** argv, int first, const std::vector<std::string>& valued,
                             const std::vector<std::string>& flags);

}  // namespace crater
