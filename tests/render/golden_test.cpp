// The golden-update guard: UPDATE_GOLDENS alone must fail a golden test, never pass it.
#include "tests/render/golden.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "tests/render/render_fixture.h"

namespace teleopsim::render::test {
namespace {

TEST(GoldenGuard, RewritesOnlyWhenExplicitlyConfirmed) {
  EXPECT_EQ(GoldenActionFor(nullptr, nullptr), GoldenAction::kCompare);
  EXPECT_EQ(GoldenActionFor("", nullptr), GoldenAction::kCompare);
  EXPECT_EQ(GoldenActionFor("0", "yes"), GoldenAction::kCompare);
  EXPECT_EQ(GoldenActionFor("1", "yes"), GoldenAction::kRewrite);
  EXPECT_EQ(GoldenActionFor("1", nullptr), GoldenAction::kRefuse);
  EXPECT_EQ(GoldenActionFor("1", ""), GoldenAction::kRefuse);
  EXPECT_EQ(GoldenActionFor("1", "1"), GoldenAction::kRefuse);
  EXPECT_EQ(GoldenActionFor("yes", "yes"), GoldenAction::kRefuse);
  EXPECT_EQ(GoldenActionFor(nullptr, "yes"), GoldenAction::kCompare);
}

// Sets an environment variable (nullopt: unsets it) for a scope, restoring the old value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      old_ = old;
    }
    Set(value);
  }
  ~ScopedEnv() { Set(old_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  void Set(const std::optional<std::string>& value) {
    if (value) {
      setenv(name_, value->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  const char* name_;
  std::optional<std::string> old_;
};

// End to end through MatchesGolden, with a name that has no golden: a refusal writes nothing.
TEST_F(RenderTest, UpdateGoldensAloneFailsAndWritesNothing) {
  const std::filesystem::path would_be =
      std::filesystem::path(TELEOPSIM_GOLDEN_DIR) / "guard_never_written.png";
  ASSERT_FALSE(std::filesystem::exists(would_be));
  const Image image = RenderScene(CameraMode::kTop, WithoutHud());
  ::testing::AssertionResult result = ::testing::AssertionSuccess();
  {
    const ScopedEnv update("UPDATE_GOLDENS", "1");
    const ScopedEnv confirm("UPDATE_GOLDENS_CONFIRM", std::nullopt);
    result = MatchesGolden(image, "guard_never_written", CompareTolerance{4, 0.005});
  }
  const bool written = std::filesystem::exists(would_be);
  std::filesystem::remove(would_be);  // keep the source tree clean even when the guard broke
  EXPECT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("UPDATE_GOLDENS_CONFIRM=yes"), std::string::npos)
      << result.message();
  EXPECT_FALSE(written);
}

}  // namespace
}  // namespace teleopsim::render::test
