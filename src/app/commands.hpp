// The subcommands of the crater program, one file each. Each returns the exit code
// (INTERFACES.md); errors are exceptions caught once in main.
#pragma once

namespace crater {

int runCommand(int argc, char** argv);
int checkCommand(int argc, char** argv);

}  // namespace crater
