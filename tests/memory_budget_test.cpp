// The early memory check: what the process can get and holds is read from the kernel, and a run
// whose estimate does not fit fails with a message that names the file and the figures.

#include <gtest/gtest.h>

#include <vector>

#include "apps/pipeline/memory_budget.hpp"
#include "core/errors.hpp"

namespace fa {
namespace {

TEST(MemoryBudget, ReadsWhatTheProcessHoldsAndCanGet) {
  const std::optional<std::uint64_t> available = available_memory_bytes();
  ASSERT_TRUE(available.has_value());
  EXPECT_GT(*available, 0u);
  const std::uint64_t before = resident_memory_bytes();
  EXPECT_GT(before, 0u);
  std::vector<char> block(64 << 20, 1);  // touched, so resident
  EXPECT_GE(resident_memory_bytes(), before + (32u << 20));
  EXPECT_EQ(block[12345], 1);
}

TEST(MemoryBudget, ARunThatCannotFitFailsEarlyWithItsFigures) {
  EXPECT_NO_THROW(check_memory_budget("small.obj", 1000));
  try {
    check_memory_budget("huge.obj", 2000, {.bytes_per_triangle = 1e18});
    ADD_FAILURE() << "no error";
  } catch (const ResourceLimitError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("huge.obj: 2000 triangles need about ", 0), 0u) << message;
    EXPECT_NE(message.find("are available"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace fa
