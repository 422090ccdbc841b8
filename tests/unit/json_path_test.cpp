#include <gtest/gtest.h>

#include "sweep/error.hpp"
#include "sweep/json_path.hpp"

using json = nlohmann::json;
using sweep::ParamPath;

TEST(ParamPath, ParsesKeysAndIndices) {
    const auto p = ParamPath::parse("cars[5].weight_kips", "/axes/0/param");
    EXPECT_EQ(p.pattern(), "cars[].weight_kips");
    EXPECT_EQ(p.pointer(), "/cars/5/weight_kips");
    ASSERT_EQ(p.tokens().size(), 3u);
    EXPECT_EQ(std::get<std::size_t>(p.tokens()[1]), 5u);
}

TEST(ParamPath, RejectsMalformedPathsWithThePointer) {
    for (const char* bad : {"", "a..b", "a.", "[1]", "a[x]", "a[]", "a[1]b"}) {
        try {
            ParamPath::parse(bad, "/axes/3/param");
            FAIL() << "accepted " << bad;
        } catch (const sweep::InputError& e) {
            EXPECT_EQ(e.pointer(), "/axes/3/param") << bad;
            EXPECT_NE(e.message().find("malformed parameter path"), std::string::npos) << e.what();
        }
    }
}

TEST(ParamPath, AssignCreatesObjectsButNotArrayElements) {
    json input = {{"cars", json::array({json::object(), json::object()})}};
    ParamPath::parse("obstacle.height_in", "").assign(input, 3.15);
    EXPECT_EQ(input["obstacle"]["height_in"], 3.15);
    ParamPath::parse("cars[1].weight_kips", "").assign(input, 85.5);
    EXPECT_EQ(input["cars"][1]["weight_kips"], 85.5);
    EXPECT_THROW(ParamPath::parse("cars[2].weight_kips", "").assign(input, 1.0), std::out_of_range);
}

TEST(DeepMerge, MergesObjectsAndReplacesArrays) {
    json target = {{"a", {{"x", 1}, {"y", 2}}}, {"list", {1, 2, 3}}};
    sweep::deep_merge(target, {{"a", {{"y", 5}}}, {"list", {9}}});
    EXPECT_EQ(target, json({{"a", {{"x", 1}, {"y", 5}}}, {"list", {9}}}));
}
