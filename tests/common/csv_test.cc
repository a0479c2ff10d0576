#include "common/csv.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace softbench {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(CsvTest, ParsesHeaderAndRows) {
  const CsvTable t = ParseCsv("a,b\n1,2.5\n\n3,-4e-2\n", "t.csv", {"a", "b"});
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.Column("b", "t.csv"), 1);
  EXPECT_DOUBLE_EQ(t.rows[1][1], -0.04);
}

TEST(CsvTest, RejectsNaNNamingLineAndColumn) {
  EXPECT_THAT([&] { ParseCsv("a,b\n1,2\n3,nan\n", "s.csv", {"a"}); },
              ThrowsMessage<InputError>(HasSubstr("s.csv line 3: column b = 'nan'")));
}

TEST(CsvTest, RejectsMissingColumnAndRaggedRow) {
  EXPECT_THROW(ParseCsv("a\n1\n", "s.csv", {"a", "zz"}), InputError);
  EXPECT_THAT([&] { ParseCsv("a,b\n1\n", "s.csv", {}); },
              ThrowsMessage<InputError>(HasSubstr("line 2: expected 2 values, got 1")));
}

TEST(CsvTest, RejectsEmptyAndGarbage) {
  EXPECT_THROW(ParseCsv("", "e.csv", {}), InputError);
  EXPECT_THROW(ParseCsv("a\n1x\n", "e.csv", {}), InputError);
}

TEST(CsvTest, FormatsIntegersWithoutFraction) {
  EXPECT_EQ(FormatCsvNumber(42), "42");
  EXPECT_EQ(FormatCsvNumber(0.5), "0.5");
}

}  // namespace
}  // namespace softbench
