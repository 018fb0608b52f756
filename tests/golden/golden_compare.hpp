// Comparing a rendered image with its reference PNG in tests/golden/data/.
//
// Tolerance: every channel of every pixel within kGoldenTolerance (2 of 255) of the
// reference, which absorbs rounding differences in anti-aliased edges and nothing a person
// would see. On failure the test writes golden_failures/<name>_actual.png and
// <name>_diff.png (|difference| x 16, out-of-tolerance pixels in red) in the working
// directory. To make or remake the references after a deliberate change of the pictures, run
// the golden test program itself with CRATER_UPDATE_GOLDEN=1 (docs/reliability.md), look at
// the new PNGs, and commit them. Each test that wrote a reference is reported skipped
// ("reference updated"), not passed. The update is refused, as a failure, under ctest
// (which sets CRATER_UNDER_CTEST=1, tests/CMakeLists.txt) and under CI=true, so that no
// suite run can pass by overwriting what it compares with.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace crater::golden {

inline constexpr int kGoldenTolerance = 2;  ///< max channel difference [of 255]

/// tests/golden/data/<name>.png in the source tree.
std::filesystem::path referencePath(const std::string& name);

/// Success when the image matches tests/golden/data/<name>.png within the tolerance. With
/// CRATER_UPDATE_GOLDEN=1 it writes the image as the new reference instead and marks the
/// running test skipped ("reference updated"); under ctest or CI that is refused, a failure.
::testing::AssertionResult matchesGolden(const Image& image, const std::string& name);

/// Why an update of the references is refused here: under ctest (CRATER_UNDER_CTEST=1) or
/// CI (CI=true); empty where it is allowed.
std::string goldenUpdateRefusal();

/// A fresh empty folder for one test's files, under the system's temp directory.
std::filesystem::path scratchDir(const std::string& test_name);

}  // namespace crater::golden
