// The model API's declaration builders: each add() hands back the index of what it declared.
#include <gtest/gtest.h>

#include "sweep/output_builder.hpp"

namespace sweep {
namespace {

TEST(OutputBuilder, HandsBackEachIndexInDeclarationOrder) {
    OutputBuilder b;
    const std::uint32_t peak = b.add({"peak_m", "m", "largest |x|"});
    const std::uint32_t mode = b.add({"mode_{i}_hz", "Hz", "mode frequencies", true});
    EXPECT_EQ(peak, 0U);
    EXPECT_EQ(mode, 1U);
    EXPECT_EQ(b.size(), 2U);
    const std::vector<OutputDecl> decls = b.take();
    ASSERT_EQ(decls.size(), 2U);
    EXPECT_EQ(decls[peak].name, "peak_m");
    EXPECT_EQ(decls[mode].name, "mode_{i}_hz");
    EXPECT_TRUE(decls[mode].indexed);
    EXPECT_EQ(b.size(), 0U);  // take() leaves the builder empty
}

int builds = 0;
std::vector<SeriesDecl> build_series() {
    ++builds;
    SeriesBuilder b;
    b.add({"time_s", "s", "time"});
    return b.take();
}

TEST(OutputBuilder, BuiltOnceBuildsOnTheFirstCallOnly) {
    const auto& first = built_once<build_series>();
    const auto& second = built_once<build_series>();
    EXPECT_EQ(&first, &second);
    EXPECT_EQ(builds, 1);
    EXPECT_EQ(first.at(0).name, "time_s");
}

}  // namespace
}  // namespace sweep
