#include <gtest/gtest.h>

#include <stdexcept>

#include "sweep/parameter_builder.hpp"

using namespace sweep::declare;
using sweep::ParameterDecl;
using sweep::ValueType;
using json = nlohmann::json;

TEST(ParameterBuilder, BuildsEveryFieldOfADeclaration) {
    const ParameterDecl d = number("vehicle.mass_lb", "lb").by_default(10.0).above(0).at_most(100).doc("mass");
    EXPECT_EQ(d.path, "vehicle.mass_lb");
    EXPECT_EQ(d.type, ValueType::number);
    EXPECT_EQ(d.unit, "lb");
    EXPECT_EQ(d.default_value, json(10.0));
    EXPECT_EQ(d.minimum, 0.0);
    EXPECT_TRUE(d.minimum_exclusive);
    EXPECT_EQ(d.maximum, 100.0);
    EXPECT_FALSE(d.maximum_exclusive);
    EXPECT_EQ(d.description, "mass");
}

TEST(ParameterBuilder, RequiredUnlessDefaultedAndUnboundedUnlessBounded) {
    const ParameterDecl d = number("x_in", "in");
    EXPECT_TRUE(d.default_value.is_null());
    EXPECT_FALSE(d.minimum || d.maximum);
    const ParameterDecl s = string("format").by_default("auto").one_of({"auto", "csv"});
    EXPECT_EQ(s.type, ValueType::string);
    EXPECT_EQ(s.unit, "");
    EXPECT_EQ(s.choices, (std::vector<std::string>{"auto", "csv"}));
    EXPECT_EQ(ParameterDecl(integer("count")).unit, "1");
    EXPECT_EQ(ParameterDecl(integer("units", "")).unit, "");
    EXPECT_EQ(ParameterDecl(object("vehicle")).type, ValueType::object);
    EXPECT_EQ(ParameterDecl(array("cars")).type, ValueType::array);
    EXPECT_EQ(ParameterDecl(boolean("on")).type, ValueType::boolean);
    EXPECT_EQ(ParameterDecl(any("notes")).type, ValueType::any);
}

TEST(ParameterBuilder, BoundsFromARangeAndBack) {
    sweep::Range r;
    r.min = 0.0;
    r.max = 360.0;
    r.min_exclusive = r.max_exclusive = true;
    const ParameterDecl d = number("angle_deg", "deg").within(r);
    EXPECT_EQ(range_of(d).describe(), "in (0, 360)");
    const ParameterDecl b = number("raf", "1").between(0, 2);
    EXPECT_EQ(range_of(b).describe(), "in [0, 2]");
    EXPECT_EQ(range_of(ParameterDecl(number("v", "in/s").below(3))).describe(), "< 3");
}

TEST(ParameterBuilder, ImporterRangeMessagesSpeakLikeTheValidator) {
    const std::vector<ParameterDecl> decls = {number("supports[].radius_in", "in").above(0),
                                              number("raf", "1").between(0, 2)};
    const auto& radius = declaration(decls, "supports[].radius_in");
    EXPECT_EQ(out_of_range(radius, 14.0, "EFFRAD(2)", "supports[1].radius_in"), std::nullopt);
    EXPECT_EQ(out_of_range(radius, -14.0, "EFFRAD(2)", "supports[1].radius_in"),
              "EFFRAD(2) = -14 out of range for \"supports[1].radius_in\" (expected a number > 0 in)");
    EXPECT_EQ(out_of_range(declaration(decls, "raf"), 2.5, "RAF", "raf"),
              "RAF = 2.5 out of range for \"raf\" (expected a number in [0, 2])");
    EXPECT_THROW(declaration(decls, "nope"), std::logic_error);
}
