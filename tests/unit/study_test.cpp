#include <cmath>
#include <filesystem>
#include <unistd.h>
#include <fstream>

#include <gtest/gtest.h>

#include "sweep/error.hpp"
#include "sweep/study.hpp"

namespace fs = std::filesystem;

namespace {
std::string error_of(const std::string& text, const fs::path& file = "/tmp/study.json") {
    try {
        sweep::parse_study(text, file);
    } catch (const sweep::FileInputError& e) {
        return e.what();
    }
    return "no error";
}

fs::path temp_dir() {
    const auto dir = fs::temp_directory_path() / ("sweep-study-test-" + std::to_string(::getpid()));
    fs::create_directories(dir / "vehicles");
    return dir;
}
}  // namespace

TEST(Study, SyntaxErrorsGiveLineAndColumn) {
    EXPECT_EQ(error_of("{\n  \"model\": \"oscillator\",\n  \"axes\": [,]\n}"),
              "/tmp/study.json: line 3, column 12: invalid JSON: syntax error while parsing value - unexpected ','; "
              "expected '[', '{', or a literal");
}

TEST(Study, StructureErrorsNameThePointer) {
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"param": "x", "values": []}]})"),
              "/tmp/study.json: /axes/0/values: expected a non-empty array");
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axis": []})"),
              "/tmp/study.json: /axis: unknown field \"axis\" (did you mean \"axes\"?)");
    EXPECT_EQ(error_of(R"({"axes": []})"), "/tmp/study.json: /model: missing required field (expected a string)");
}

TEST(Study, RefsAreInlinedRelativeToTheCitingFile) {
    const auto dir = temp_dir();
    std::ofstream(dir / "vehicles" / "v.json") << R"({"mass_kg": 2.0, "inner": {"$ref": "w.json"}})";
    std::ofstream(dir / "vehicles" / "w.json") << R"({"k": 1})";
    const auto s = sweep::parse_study(R"({"model": "m", "base": {"vehicle": {"$ref": "vehicles/v.json", "mass_kg": 3.0}}})",
                                      dir / "study.json");
    EXPECT_EQ(s.base["vehicle"]["mass_kg"], 3.0);  // overrides win
    EXPECT_EQ(s.base["vehicle"]["inner"]["k"], 1);
    ASSERT_EQ(s.refs.size(), 2u);
    const auto [file, pointer] = s.locate("/base/vehicle/inner/k");
    EXPECT_EQ(file.filename(), "w.json");
    EXPECT_EQ(pointer, "/k");
    // a value written beside the $ref belongs to the study, not to the referenced file
    const auto [override_file, override_pointer] = s.locate("/base/vehicle/mass_kg");
    EXPECT_EQ(override_file.filename(), "study.json");
    EXPECT_EQ(override_pointer, "/base/vehicle/mass_kg");
    fs::remove_all(dir);
}

TEST(Study, MissingRefIsNamed) {
    EXPECT_EQ(error_of(R"({"model": "m", "base": {"v": {"$ref": "nowhere.json"}}})", "/tmp/x/study.json"),
              "/tmp/x/study.json: /base/v/$ref: cannot open $ref file \"nowhere.json\" (paths are relative to the citing file)");
}

TEST(Study, ShaIsOfTheCanonicalDocument) {
    const auto a = sweep::parse_study(R"({"model": "m", "base": {"a": 1, "b": 2}})", "/tmp/a.json");
    const auto b = sweep::parse_study("{\"base\": {\"b\": 2,\n \"a\": 1}, \"model\": \"m\"}", "/tmp/b.json");
    EXPECT_EQ(a.sha256, b.sha256);
    const auto c = sweep::parse_study(R"({"model": "m", "base": {"a": 1, "b": 3}})", "/tmp/c.json");
    EXPECT_NE(a.sha256, c.sha256);
}

// An axis is refused as soon as its count is known, before its values are laid out: a typo such as
// "n": 100000000 must not take gigabytes before the run limit speaks. --force lifts the study's
// limit (up to the cap of 1e8 values).
TEST(Study, AxisPastTheRunLimitIsRefusedBeforeItsValuesExist) {
    const std::string limit = R"("limits": {"max_runs": 5}, )";
    EXPECT_EQ(error_of(R"({"model": "oscillator", )" + limit + R"("axes": [{"param": "x", "linspace": {"start": 1, "stop": 2, "num": 6}}]})"),
              "/tmp/study.json: /axes/0/linspace/num: the axis has 6 values, more than the study's limit of 5 runs "
              "(raise \"limits\": {\"max_runs\": N} or pass --force)");
    EXPECT_EQ(error_of(R"({"model": "oscillator", )" + limit + R"("axes": [{"param": "x", "range": {"start": 0, "stop": 1, "step": 0.1}}]})"),
              "/tmp/study.json: /axes/0/range/step: the axis has 11 values, more than the study's limit of 5 runs "
              "(raise \"limits\": {\"max_runs\": N} or pass --force)");
    EXPECT_EQ(error_of(R"({"model": "oscillator", )" + limit +
                       R"("axes": [{"sample": {"method": "lhs", "n": 6, "params": {"x": [0, 1]}}}]})"),
              "/tmp/study.json: /axes/0/sample/n: the axis has 6 values, more than the study's limit of 5 runs "
              "(raise \"limits\": {\"max_runs\": N} or pass --force)");
    // the default limit (10^7 runs): 2^22 blocks of 3 + 2 runs, refused without laying out 10^7 x 3 values
    EXPECT_EQ(error_of(R"({"model": "oscillator", "axes": [{"saltelli": {"n": 4194304, "params": {"x": [0, 1], "y": [0, 1], "z": [0, 1]}}}]})"),
              "/tmp/study.json: /axes/0/saltelli/n: the axis has 20971520 values, more than the study's limit of 10000000 runs "
              "(raise \"limits\": {\"max_runs\": N} or pass --force)");
    EXPECT_EQ(error_of(R"({"model": "oscillator", )" + limit +
                       R"("axes": [{"morris": {"trajectories": 2, "params": {"x": [0, 1], "y": [0, 1], "z": [0, 1]}}}]})"),
              "/tmp/study.json: /axes/0/morris/trajectories: the axis has 8 values, more than the study's limit of 5 runs "
              "(raise \"limits\": {\"max_runs\": N} or pass --force)");
    const auto forced = sweep::parse_study(R"({"model": "oscillator", )" + limit +
                                               R"("axes": [{"param": "x", "linspace": {"start": 1, "stop": 2, "num": 6}}]})",
                                           "/tmp/study.json", {.over_run_limit = true});
    ASSERT_EQ(forced.axes.size(), 1u);
    EXPECT_EQ(forced.axes[0].params[0].values.size(), 6u);
    // within the limit: no change
    EXPECT_EQ(error_of(R"({"model": "oscillator", )" + limit + R"("axes": [{"param": "x", "linspace": {"start": 1, "stop": 2, "num": 5}}]})"),
              "no error");
}
