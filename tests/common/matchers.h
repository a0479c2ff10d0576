#pragma once
// The gmock matchers most tests use, named once for namespace softbench and every namespace inside it,
// so that a test file writes HasSubstr(...) without a using list of its own.
#include <gmock/gmock.h>

namespace softbench {
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
using ::testing::ThrowsMessage;
}  // namespace softbench
