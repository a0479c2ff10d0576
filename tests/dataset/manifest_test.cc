#include "dataset/manifest.h"

#include <unistd.h>

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_output.h"
#include "common/content_hash.h"
#include "common/error.h"

namespace softbench::dataset {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

const std::string kHash(64, 'a');

TEST(ManifestTest, ParsesWhatManifestLineWrites) {
  const std::string text = ManifestLine("frames/000000.png", kHash) + ManifestLine("dataset.json", Sha256Hex("x"));
  const std::vector<ManifestEntry> e = ParseManifest(text, "m");
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0].path, "frames/000000.png");
  EXPECT_EQ(e[0].sha256, kHash);
  EXPECT_EQ(e[1].sha256, Sha256Hex("x"));
}

TEST(ManifestTest, RejectsMalformedLinesAndPathsOutsideTheDataset) {
  EXPECT_THAT([] { ParseManifest("abc  x\n", "m"); },
              ThrowsMessage<InputError>(HasSubstr("m line 1: expected 'SHA256  PATH'")));
  EXPECT_THAT([] { ParseManifest(kHash + " x\n", "m"); }, ThrowsMessage<InputError>(HasSubstr("m line 1")));
  EXPECT_THAT([] { ParseManifest(std::string(64, 'A') + "  x\n", "m"); }, ThrowsMessage<InputError>(HasSubstr("line 1")));
  EXPECT_THAT([] { ParseManifest(ManifestLine("../secret", kHash), "m"); },
              ThrowsMessage<InputError>(HasSubstr("m line 1: path '../secret' is not inside the dataset")));
  EXPECT_THAT([] { ParseManifest(ManifestLine("/etc/passwd", kHash), "m"); },
              ThrowsMessage<InputError>(HasSubstr("is not inside the dataset")));
  EXPECT_THAT([] { ParseManifest(ManifestLine("a", kHash) + ManifestLine("a", kHash), "m"); },
              ThrowsMessage<InputError>(HasSubstr("m line 2: a listed twice")));
}

TEST(ManifestTest, CheckEntriesFindsMissingAndDamagedFiles) {
  const fs::path d = fs::temp_directory_path() / ("softbench_manifest_test_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  WriteFileAtomically(d / "good", "good");
  WriteFileAtomically(d / "bad", "changed");
  const std::vector<ManifestEntry> entries = {
      {"good", Sha256Hex("good")}, {"bad", Sha256Hex("bad")}, {"gone", Sha256Hex("gone")}};
  const ManifestCheck c = CheckEntries(d, entries);
  EXPECT_EQ(c.checked, 3);
  EXPECT_EQ(c.missing, std::vector<std::string>{"gone"});
  EXPECT_EQ(c.damaged, std::vector<std::string>{"bad"});
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(c.Problems(), "missing: gone; damaged: bad (SHA-256 differs from manifest.sha256)");
  EXPECT_EQ(Sha256OfFile(d / "good"), Sha256Hex("good"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace softbench::dataset
