// Every test of a family has a readable name in ctest. gtest_discover_tests names each test
// after its line in `--gtest_list_tests`, and a parameter without a PrintTo appears there as
// its raw bytes ("40-byte object <F0-41 ...>"), pointers included, so the ctest names change
// from build to build. Compiled into each family; it lists the program it runs in.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>

namespace crater {
namespace {

std::string listOfThisProgram() {
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  std::string command = "'";  // appended piecewise: GCC 12 warns (-Wrestrict) on "'" + path
  command += self.string();
  command += "' --gtest_list_tests 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {};
  std::string text;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) text += buffer.data();
  ::pclose(pipe);
  return text;
}

TEST(TestNames, ParametersPrintReadably) {
  const std::string list = listOfThisProgram();
  ASSERT_NE(list.find("TestNames."), std::string::npos) << "no test list:\n" << list;
  std::istringstream lines(list);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.find("-byte object <"), std::string::npos)
        << "a test parameter printed as raw bytes (give its type a PrintTo): " << line;
  }
}

}  // namespace
}  // namespace crater
