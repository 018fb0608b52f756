// Comparing a rendered image with its reference PNG in tests/golden/data/.
//
// Tolerance: every channel of every pixel within kGoldenTolerance (2 of 255) of the
// reference, which absorbs rounding differences in anti-aliased edges and nothing a person
// would see. On failure the test writes golden_failures/<name>_actual.png and
// <name>_diff.png (|difference| x 16, out-of-tolerance pixels in red) in the working
// directory. To make or remake the references after a deliberate change of the pictures, run
// the tests with CRATER_UPDATE_GOLDEN=1, look at the new PNGs, and commit them.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace crater::golden {

inline constexpr int kGoldenTolerance = 2;  ///< max channel difference [of 255]

/// tests/golden/data/<name>.png in the source tree.
std::filesystem::path referencePath(const std::string& name);

/// Success when the image matches tests/golden/data/<name>.png within the tolerance (or,
/// with CRATER_UPDATE_GOLDEN=1, after writing it as the new reference).
::testing::AssertionResult matchesGolden(const Image& image, const std::string& name);

/// A fresh empty folder for one test's files, under the system's temp directory.
std::filesystem::path scratchDir(const std::string& test_name);

}  // namespace crater::golden
