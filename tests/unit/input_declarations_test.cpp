// InputView read through a model's declarations: the range, default and choices of each field come
// from its ParameterDecl, and a read the declarations do not cover is a programming error.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

#include "sweep/input_declarations.hpp"
#include "sweep/parameter_builder.hpp"

using sweep::InputDeclarations;
using sweep::InputView;
using sweep::ParameterDecl;
using json = nlohmann::json;

namespace {

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const sweep::InputError& e) {
        return e.what();
    } catch (const std::logic_error& e) {
        return std::string("logic_error: ") + e.what();
    }
    return "no error";
}

const std::vector<ParameterDecl>& decls() {
    using namespace sweep::declare;
    static const std::vector<ParameterDecl> d = {
        number("height_in", "in").above(0),
        number("grade_percent", "%").by_default(2.5).between(-100, 100),
        integer("count").by_default(4).between(0, 10),
        string("mode").by_default("legacy").one_of({"legacy", "tight"}),
        string("name").by_default(""),
        boolean("snap").by_default(true),
        object("options").by_default(json::object()),
        number("options.raf", "1").by_default(0.5).between(0, 2),
        array("supports"),
        number("supports[].x_in", "in").at_least(0),
        array("a"),
        number("a[]", "1").at_least(0),
        object("notes"),
        any("powered").by_default(false),
        number("obstacle.width_in", "in").at_least(0),
    };
    return d;
}

}  // namespace

TEST(InputDeclarations, TakesRangeAndDefaultFromTheDeclaration) {
    const InputDeclarations index(decls());
    const json j = {{"height_in", 3.0}, {"supports", {{{"x_in", 1.5}}, {{"x_in", 0.0}}}}, {"a", {1, 2}}, {"obstacle", {{"width_in", 7}}}};
    const InputView in = index.view(j);
    EXPECT_EQ(in.number("height_in"), 3.0);
    EXPECT_EQ(in.number("grade_percent"), 2.5);
    EXPECT_EQ(in.integer("count"), 4);
    EXPECT_EQ(in.choice("mode"), "legacy");
    EXPECT_EQ(in.string("mode"), "legacy");
    EXPECT_EQ(in.string("name"), "");
    EXPECT_TRUE(in.boolean("snap"));
    EXPECT_EQ(in.object("options").number("raf"), 0.5);  // the declared default {} of an absent object
    EXPECT_EQ(in.array("supports")[0].number("x_in"), 1.5);
    EXPECT_EQ(in.numbers("a"), (std::vector<double>{1, 2}));
    EXPECT_EQ(*in.value("powered"), json(false));
    EXPECT_EQ(in.object("obstacle").number("width_in"), 7.0);  // an undeclared intermediate object
}

TEST(InputDeclarations, ErrorsAreTheUndeclaredReadersMessages) {
    const InputDeclarations index(decls());
    const json j = {{"height_in", 0.0}, {"count", 11}, {"mode", "fast"}, {"supports", {{{"x_in", -1}}}}, {"a", {-2}}};
    const InputView in = index.view(j, "/base");
    EXPECT_EQ(error_of([&] { in.number("height_in"); }), "/base/height_in: value 0 out of range (expected a number > 0)");
    EXPECT_EQ(error_of([&] { in.integer("count"); }), "/base/count: value 11 out of range (expected an integer in [0, 10])");
    EXPECT_EQ(error_of([&] { in.string("mode"); }), "/base/mode: unknown value \"fast\" (expected one of \"legacy\", \"tight\")");
    EXPECT_EQ(error_of([&] { in.array("supports")[0].number("x_in"); }),
              "/base/supports/0/x_in: value -1 out of range (expected a number >= 0)");
    EXPECT_EQ(error_of([&] { in.numbers("a"); }), "/base/a/0: value -2 out of range (expected a number >= 0)");
    const json nothing = json::object();  // (a view keeps a pointer to its JSON)
    const InputView empty = index.view(nothing);
    EXPECT_EQ(error_of([&] { empty.number("height_in"); }), "/height_in: missing required field (expected a number > 0)");
}

TEST(InputDeclarations, AReadTheDeclarationsDoNotCoverIsAProgrammingError) {
    const InputDeclarations index(decls());
    const json j = {{"height_in", 1.0}, {"supports", json::array({json::object()})}};
    const InputView in = index.view(j);
    EXPECT_EQ(error_of([&] { in.number("hieght_in"); }), "logic_error: the model reads \"hieght_in\", which it does not declare");
    EXPECT_EQ(error_of([&] { in.has("hieght_in"); }), "logic_error: the model reads \"hieght_in\", which it does not declare");
    EXPECT_EQ(error_of([&] { in.array("supports")[0].number("z_in"); }),
              "logic_error: the model reads \"supports[].z_in\", which it does not declare");
    EXPECT_EQ(error_of([&] { in.integer("height_in"); }),
              "logic_error: the model's read of \"height_in\": read as an integer, declared a number");
    EXPECT_EQ(error_of([&] { in.number("height_in", {.min = 0.0}); }),
              "logic_error: the model's read of \"height_in\": its range is declared: read it without one");
    EXPECT_EQ(error_of([&] { in.number_or("grade_percent", 0.0); }),
              "logic_error: the model's read of \"grade_percent\": its default is declared: read it with number()");
    EXPECT_EQ(error_of([&] { in.choice("mode", {"legacy"}); }),
              "logic_error: the model's read of \"mode\": its choices are declared: read it without them");
    EXPECT_EQ(error_of([&] { in.choice("name"); }),
              "logic_error: the model's read of \"name\": declares no choices: read it with string()");
    const InputView undeclared(j, "");
    EXPECT_EQ(error_of([&] { undeclared.choice("mode"); }), "logic_error: choice(\"mode\") without choices, read without declarations");
}

TEST(InputDeclarations, InsideAnOpenContainerTheViewIsUndeclared) {
    const InputDeclarations index(decls());
    const json j = {{"notes", {{"anything", 3}}}};
    const InputView notes = index.view(j).object("notes");
    EXPECT_FALSE(notes.declared());
    EXPECT_EQ(notes.number("anything"), 3.0);
    // ... until it is read as another declared path
    const json s = {{"x_in", 2.0}};
    const json list = {{"supports", {s}}};
    const InputView like = index.view(list).array("supports")[0];
    EXPECT_EQ(InputView(s, "/car_types/box").declared_like(like).number("x_in"), 2.0);
}

TEST(InputDeclarations, OnlyAcceptsTheDeclaredKeys) {
    const InputDeclarations index(decls());
    const json j = {{"options", {{"rfa", 1.0}}}};
    EXPECT_EQ(error_of([&] { index.view(j).object("options").only(); }), "/options/rfa: unknown field \"rfa\" (did you mean \"raf\"?)");
    const json good = {{"options", {{"raf", 1.0}}}};
    EXPECT_EQ(error_of([&] { index.view(good).object("options").only(); }), "no error");
}

TEST(InputDeclarations, RecordsWhichDeclarationsWereRead) {
    const InputDeclarations index(decls(), true);
    const json j = {{"height_in", 1.0}, {"options", json::object()}};
    const InputView in = index.view(j);
    in.number("height_in");
    in.object("options").number("raf");
    in.has("count");  // asking is not reading
    EXPECT_EQ(index.unread(), (std::vector<std::string>{"grade_percent", "count", "mode", "name", "snap", "supports", "supports[].x_in",
                                                        "a", "a[]", "notes", "powered", "obstacle.width_in"}));
}
