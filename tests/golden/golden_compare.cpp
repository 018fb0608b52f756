#include "golden/golden_compare.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "render/png_io.hpp"

#ifndef CRATER_SOURCE_DIR
#error "golden tests need CRATER_SOURCE_DIR (tests/CMakeLists.txt defines it)"
#endif

namespace crater::golden {

std::filesystem::path referencePath(const std::string& name) {
  return std::filesystem::path(CRATER_SOURCE_DIR) / "tests" / "golden" / "data" / (name + ".png");
}

std::filesystem::path scratchDir(const std::string& test_name) {
  const auto dir = std::filesystem::temp_directory_path() / "crater_golden_tests" / test_name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

namespace {

bool environmentIs(const char* name, const char* value) {
  const char* set = std::getenv(name);
  return set != nullptr && std::string(set) == value;
}

::testing::AssertionResult compare(const Image& image, const std::string& name) {
  const std::filesystem::path reference = referencePath(name);
  if (!std::filesystem::exists(reference)) {
    return ::testing::AssertionFailure()
           << "no reference " << reference
           << " (make it with CRATER_UPDATE_GOLDEN=1 build/tests/golden_tests, docs/reliability.md)";
  }
  const Image expected = readPng(reference);
  if (expected.width != image.width || expected.height != image.height) {
    return ::testing::AssertionFailure() << name << ": size " << image.width << "x"
                                         << image.height << ", reference " << expected.width
                                         << "x" << expected.height;
  }
  Image diff(image.width, image.height);
  int worst = 0;
  long over = 0;
  for (std::size_t p = 0; p < image.rgba.size(); p += 4) {
    int pixel_worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int d = std::abs(int{image.rgba[p + c]} - int{expected.rgba[p + c]});
      pixel_worst = std::max(pixel_worst, d);
      diff.rgba[p + c] = static_cast<std::uint8_t>(std::min(255, d * 16));
    }
    diff.rgba[p + 3] = 255;
    if (pixel_worst > kGoldenTolerance) {
      ++over;
      diff.rgba[p] = 255;
      diff.rgba[p + 1] = diff.rgba[p + 2] = 0;
    }
    worst = std::max(worst, pixel_worst);
  }
  if (over == 0) return ::testing::AssertionSuccess();
  const auto dir = std::filesystem::current_path() / "golden_failures";
  std::filesystem::create_directories(dir);
  writePng(dir / (name + "_actual.png"), image);
  writePng(dir / (name + "_diff.png"), diff);
  return ::testing::AssertionFailure()
         << name << ": " << over << " pixels differ by more than " << kGoldenTolerance
         << " (worst " << worst << "); see " << (dir / (name + "_diff.png"))
         << " and _actual.png; if the change is intended, update the references with "
            "CRATER_UPDATE_GOLDEN=1 build/tests/golden_tests (docs/reliability.md)";
}


}  // namespace

std::string goldenUpdateRefusal() {
  if (environmentIs("CRATER_UNDER_CTEST", "1")) return "under ctest (CRATER_UNDER_CTEST=1)";
  if (environmentIs("CI", "true")) return "under CI (CI=true)";
  return "";
}

::testing::AssertionResult matchesGolden(const Image& image, const std::string& name) {
  if (!environmentIs("CRATER_UPDATE_GOLDEN", "1")) return compare(image, name);
  const std::string refusal = goldenUpdateRefusal();
  if (!refusal.empty()) {
    return ::testing::AssertionFailure()
           << "CRATER_UPDATE_GOLDEN=1 is refused " << refusal
           << ": a suite run must compare with the references, not overwrite them; run "
              "build/tests/golden_tests directly to update them (docs/reliability.md)";
  }
  const std::filesystem::path reference = referencePath(name);
  writePng(reference, image);
  // Reported as skipped, not passed: nothing was compared. A skip recorded here (what
  // GTEST_SKIP does, without returning from the test) lets every reference of the test be
  // written.
  ::testing::internal::AssertHelper(::testing::TestPartResult::kSkip, __FILE__, __LINE__,
                                    "reference updated") = ::testing::Message()
                                                           << "wrote " << reference.string()
                                                           << "; look at it before committing it";
  return ::testing::AssertionSuccess();
}

}  // namespace crater::golden
