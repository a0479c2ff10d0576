#include "dataset/recorded_sensors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/error.h"

namespace softbench::dataset {
namespace {
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

TEST(RecordedSensorsTest, RequiredColumnsOnlyInAnyOrderWithDefaults) {
  const auto s = ParseRecordedSensors("f3,p1,p2,p3,f1,f2,extra\n1,2,3,4,5,6,7\n11,12,13,14,15,16,17\n", "s", 20);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[1].frame, 1);
  EXPECT_DOUBLE_EQ(s[1].time_s, 1 / 20.0);
  EXPECT_EQ(s[1].finger_counts, (std::array<double, 3>{12, 13, 14}));
  EXPECT_EQ(s[1].strain_counts, (std::array<double, 3>{15, 16, 11}));
  EXPECT_EQ(s[1].spread_counts, 0);
}

TEST(RecordedSensorsTest, OptionalColumnsAreChecked) {
  const auto s = ParseRecordedSensors("frame,time_s,spread,p1,p2,p3,f1,f2,f3\n0,0.5,9,1,2,3,4,5,6\n1,0.6,9,1,2,3,4,5,6\n",
                                      "s", 30);
  EXPECT_DOUBLE_EQ(s[1].time_s, 0.6);
  EXPECT_EQ(s[1].spread_counts, 9);
  EXPECT_THAT([] { ParseRecordedSensors("frame,p1,p2,p3,f1,f2,f3\n0,1,2,3,4,5,6\n2,1,2,3,4,5,6\n", "s", 30); },
              ThrowsMessage<InputError>("s line 3: column frame = 2, expected 1"));
  EXPECT_THAT([] { ParseRecordedSensors("time_s,p1,p2,p3,f1,f2,f3\n1,1,2,3,4,5,6\n1,1,2,3,4,5,6\n", "s", 30); },
              ThrowsMessage<InputError>(HasSubstr("s line 3: column time_s = 1, expected more than 1")));
  EXPECT_THAT([] { ParseRecordedSensors("p1,p2,p3,f1,f2\n1,2,3,4,5\n", "s", 30); },
              ThrowsMessage<InputError>("s: missing column 'f3'"));
  EXPECT_THAT([] { ParseRecordedSensors("p1,p2,p3,f1,f2,f3\n", "s", 30); },
              ThrowsMessage<InputError>("s: no rows (expected one per frame)"));
  EXPECT_THAT([] { ParseRecordedSensors("p1,p2,p3,f1,f2,f3\n1,2,inf,4,5,6\n", "s", 30); },
              ThrowsMessage<InputError>("s line 2: column p3 = 'inf', expected a finite number"));
  // The bound of a dataset's own sensors.csv, which import writes from these rows.
  EXPECT_THAT([] { ParseRecordedSensors("p1,p2,p3,f1,f2,f3,spread\n1,2,3,4,5,6,-3e9\n", "s", 30); },
              ThrowsMessage<InputError>("s line 2: column spread = -3000000000, expected within +-2147483648 counts"));
}

}  // namespace
}  // namespace softbench::dataset
