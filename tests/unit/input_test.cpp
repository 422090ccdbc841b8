#include <gtest/gtest.h>

#include <functional>

#include "sweep/input.hpp"

using sweep::InputView;
using json = nlohmann::json;

namespace {
std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const sweep::InputError& e) {
        return e.what();
    }
    return "no error";
}
}  // namespace

TEST(InputView, ReadsTypedFieldsWithDefaults) {
    const json j = {{"h_in", 3.5}, {"n", 4}, {"on", true}, {"name", "m151"}, {"xs", {1, 2}}};
    const InputView in(j, "/vehicle");
    EXPECT_EQ(in.number("h_in"), 3.5);
    EXPECT_EQ(in.integer("n"), 4);
    EXPECT_TRUE(in.boolean("on"));
    EXPECT_EQ(in.string("name"), "m151");
    EXPECT_EQ(in.number_or("missing", 7.0), 7.0);
    EXPECT_EQ(in.numbers("xs"), (std::vector<double>{1, 2}));
}

TEST(InputView, ErrorsNameThePointerAndTheExpectation) {
    const json j = {{"w", -1.0}, {"n", 2.5}, {"s", 3}, {"kind", "bogus"}, {"list", {1}}};
    const InputView in(j, "/cars/2");
    EXPECT_EQ(error_of([&] { in.number("w", {.min = 0.0, .min_exclusive = true}); }),
              "/cars/2/w: value -1 out of range (expected a number > 0)");
    EXPECT_EQ(error_of([&] { in.number("absent"); }), "/cars/2/absent: missing required field (expected a number)");
    EXPECT_EQ(error_of([&] { in.integer("n"); }), "/cars/2/n: expected an integer, got a number");
    EXPECT_EQ(error_of([&] { in.string("s"); }), "/cars/2/s: expected a string, got an integer");
    EXPECT_EQ(error_of([&] { in.choice("kind", {"tank", "box"}); }),
              "/cars/2/kind: unknown value \"bogus\" (expected one of \"tank\", \"box\")");
    EXPECT_EQ(error_of([&] { in.array("list", 2); }), "/cars/2/list: expected an array of at least 2 elements, got 1");
    EXPECT_EQ(error_of([&] { in.only({"w", "n", "s", "kind", "lists"}); }),
              "/cars/2/list: unknown field \"list\" (did you mean \"lists\"?)");
}

TEST(Range, DescribesItself) {
    EXPECT_EQ((sweep::Range{.min = 0.0, .max = 90.0}).describe(), "in [0, 90]");
    EXPECT_EQ((sweep::Range{.min = 0.0, .min_exclusive = true}).describe(), "> 0");
    EXPECT_FALSE((sweep::Range{}).contains(std::nan("")));
}

TEST(DidYouMean, SuggestsOnlyCloseWords) {
    EXPECT_EQ(sweep::did_you_mean("hieght_in", {"height_in", "width_in"}).value_or(""), "height_in");
    EXPECT_FALSE(sweep::did_you_mean("completely_else", {"height_in", "width_in"}).has_value());
}

TEST(InputView, OnlyTellsNamesOfOneLengthAndFirstLetterApart) {
    const json j = {{"mass_lb", 1.0}, {"mass_in", 2.0}, {"", 3.0}};
    const InputView in(j, "/car");
    EXPECT_NO_THROW(in.only({"mass_in", "mass_lb", ""}));
    EXPECT_EQ(error_of([&] { in.only({"mass_lb", "mast_in", ""}); }),
              "/car/mass_in: unknown field \"mass_in\" (did you mean \"mast_in\"?)");
    EXPECT_EQ(error_of([&] { in.only({"mass_lb", "mass_in"}); }), "/car/: unknown field \"\"");
}

TEST(InputView, PointersEscapeTildeAndSlash) {
    const json j = {{"a/b", {{"c~d", {{"x", -1.0}}}}}, {"plain", {{"x", "text"}}}};
    const InputView in(j, "/base");
    EXPECT_EQ(error_of([&] { in.object("a/b").object("c~d").number("x", {.min = 0.0}); }),
              "/base/a~1b/c~0d/x: value -1 out of range (expected a number >= 0)");
    EXPECT_EQ(error_of([&] { in.object("plain").number_or("x", 1.0); }), "/base/plain/x: expected a number, got a string");
    EXPECT_EQ(in.object("plain").number_or("absent", 1.5), 1.5);
    EXPECT_EQ(in.object("plain").integer_or("absent", 4), 4);
}
