// The scene keys of a given bed: bed.file is relative to the scene file's folder and kept
// absolute, the keys survive the writer's round trip, and bad values name the key.
#include <gtest/gtest.h>

#include <string>

#include "core/errors.hpp"
#include "scene/scene_reader.hpp"

namespace crater {
namespace {

const std::string kBox = "domain: {width: 0.1, height: 0.2}\n";

std::string errorOf(const std::string& text) {
  try {
    parseScene(text, "/data/scenes/a.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(BedFileKeys, FileIsRelativeToTheSceneFilesFolder) {
  EXPECT_EQ(parseScene(kBox + "bed: {file: beds/p.csv}\n", "/data/scenes/a.yaml").bed.file,
            "/data/scenes/beds/p.csv");
  EXPECT_EQ(parseScene(kBox + "bed: {file: ../p.csv}\n", "/data/scenes/a.yaml").bed.file,
            "/data/p.csv");
  EXPECT_EQ(parseScene(kBox + "bed: {file: /elsewhere/p.csv}\n", "/data/scenes/a.yaml").bed.file,
            "/elsewhere/p.csv");
  // --set paths are read the same way.
  EXPECT_EQ(parseScene(kBox + "bed: {count: 10}\n", "/data/scenes/a.yaml", {"bed.file=q.data"}).bed.file,
            "/data/scenes/q.data");
}

TEST(BedFileKeys, DefaultsAndTheWritersRoundTrip) {
  const SceneDef s = parseScene(kBox + "bed: {file: p.dump, format: lammps-dump, overlap_tolerance: 0.02, "
                                       "relax: 5.0e-3}\n",
                                "/data/a.yaml");
  EXPECT_EQ(s.bed.format, "lammps-dump");
  EXPECT_EQ(s.bed.overlap_tolerance, 0.02);
  EXPECT_EQ(s.bed.relax, 5.0e-3);
  EXPECT_EQ(parseScene(writeScene(s), "/data/a.yaml"), s);
  const SceneDef d = parseScene(kBox + "bed: {file: p.csv}\n", "/data/a.yaml");
  EXPECT_EQ(d.bed.format, "csv");
  EXPECT_EQ(d.bed.overlap_tolerance, 1.0e-3);
  EXPECT_EQ(d.bed.relax, 0.0);
  // A deposited bed's scene.yaml does not grow the given bed's keys.
  EXPECT_EQ(writeScene(parseScene(kBox + "bed: {count: 10}\n", "/data/a.yaml")).find("relax"),
            std::string::npos);
}

TEST(BedFileKeys, BadValuesNameTheKey) {
  EXPECT_NE(errorOf(kBox + "bed: {file: p.csv, format: xyz}\n").find("bed.format"), std::string::npos);
  EXPECT_NE(errorOf(kBox + "bed: {file: p.csv, format: xyz}\n").find("lammps-dump"), std::string::npos);
  EXPECT_NE(errorOf(kBox + "bed: {file: p.csv, overlap_tolerance: 0}\n").find("bed.overlap_tolerance: must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(errorOf(kBox + "bed: {file: p.csv, relax: -1}\n").find("bed.relax"), std::string::npos);
  EXPECT_NE(errorOf(kBox + "bed: {file: ''}\n").find("must be the path of a packing file"), std::string::npos);
  // A given bed needs a box as a deposited one does.
  EXPECT_NE(errorOf("bed: {file: p.csv}\n").find("bed: needs a domain"), std::string::npos);
}

}  // namespace
}  // namespace crater
