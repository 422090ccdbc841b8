#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "sweep/hash.hpp"
#include "sweep/identity.hpp"
#include "sweep/study.hpp"

namespace {
namespace fs = std::filesystem;
using sweep::json;

// A model whose cars each read a profile file, named relative to the car's "dir" when it has one.
class FileReader final : public sweep::Model {
public:
    std::string_view name() const override { return "file-reader"; }
    std::string_view version() const override { return "2"; }
    std::string_view description() const override { return "reads files (identity tests)"; }
    const std::vector<sweep::ParameterDecl>& parameters() const override {
        static const std::vector<sweep::ParameterDecl> decls = [] {
            std::vector<sweep::ParameterDecl> d(4);
            d[0].path = "cars";
            d[0].type = sweep::ValueType::array;
            d[1].path = "cars[].profile";
            d[1].type = sweep::ValueType::string;
            d[1].is_file = true;
            d[1].file_base_dir = "dir";
            d[2].path = "cars[].dir";
            d[2].type = sweep::ValueType::string;
            d[3].path = "speed";
            return d;
        }();
        return decls;
    }
    const std::vector<sweep::OutputDecl>& outputs() const override {
        static const std::vector<sweep::OutputDecl> none;
        return none;
    }
    void check(const json&) const override {}
    sweep::RunResult run(const json&, const sweep::RunContext&) const override { return {}; }
};

class Identity : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("sweep-identity-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& text) {
        std::ofstream(dir_ / name, std::ios::binary) << text;
        return (dir_ / name).string();
    }
    sweep::RunIdentity identity_of(const std::string& text) {
        study_ = sweep::parse_study(text, dir_ / "s.json");
        return sweep::run_identity(study_, model_, sweep::RunPlan(study_.base, study_.axes));
    }
    std::string dir() const { return dir_.string(); }

    fs::path dir_;
    FileReader model_;
    sweep::Study study_;
};

TEST_F(Identity, EveryFileAnyRunReadsIsHashedOnce) {
    const auto a = write("a.csv", "1,2\n"), b = write("b.csv", "3,4,5\n"), c = write("c.csv", "6\n");
    // car 0 names a.csv relative to its dir; an axis moves car 1 between b and c; the speed axis
    // moves no file; a case replaces the cars, reading a again by its absolute name, and a missing file.
    const auto id = identity_of(R"({"model": "file-reader",
        "base": {"cars": [{"profile": "a.csv", "dir": ")" + dir() + R"("}, {"profile": ")" + b + R"("}]},
        "axes": [{"param": "speed", "values": [1, 2, 3]},
                 {"param": "cars[1].profile", "values": [")" + b + R"(", ")" + c + R"("]},
                 {"cases": [{}, {"cars": [{"profile": ")" + a + R"("}, {"profile": ")" + dir() + R"(/gone.csv"}]}]}]})");
    ASSERT_EQ(id.inputs.size(), 4u);
    EXPECT_EQ(id.inputs[0], (sweep::InputFile{a, 4, sweep::sha256_hex("1,2\n")}));
    EXPECT_EQ(id.inputs[1], (sweep::InputFile{b, 6, sweep::sha256_hex("3,4,5\n")}));
    EXPECT_EQ(id.inputs[2], (sweep::InputFile{c, 2, sweep::sha256_hex("6\n")}));
    EXPECT_EQ(id.inputs[3], (sweep::InputFile{dir() + "/gone.csv", -1, ""}));
    EXPECT_EQ(id.model, "file-reader");
    EXPECT_EQ(id.model_version, "2");
}

TEST_F(Identity, FieldsThatDecideNoRunAreLeftOut) {
    const auto a = write("a.csv", "1\n");
    const std::string runs = R"("model": "file-reader", "base": {"cars": [{"profile": ")" + a + R"("}]}, "axes": [{"param": "speed", "values": [1, 2]}])";
    const auto plain = identity_of("{" + runs + "}");
    const auto edited = identity_of(R"({"name": "n", "description": "d", "output": "o.h5", "limits": {"max_runs": 5}, )" + runs + "}");
    EXPECT_EQ(plain.sha256(), edited.sha256());
    EXPECT_FALSE(sweep::identity_difference(plain, edited));
    EXPECT_EQ(edited.study, json::parse("{" + runs + "}"));
}

TEST_F(Identity, DifferencesNameTheModelThenTheStudyThenTheFile) {
    const auto a = write("a.csv", "1\n");
    const std::string study = R"({"model": "file-reader", "base": {"speed": 1, "cars": [{"profile": ")" + a + R"("}]}})";
    const auto before = identity_of(study);
    write("a.csv", "1\n2\n");
    const auto after = identity_of(study);
    EXPECT_NE(before.sha256(), after.sha256());
    auto d = sweep::identity_difference(before, after);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->kind, sweep::IdentityDifference::Kind::input_file);
    EXPECT_EQ(d->path, a);
    EXPECT_EQ(sweep::describe_input(d->before), "2 bytes, sha256 " + sweep::sha256_hex("1\n").substr(0, 16));
    EXPECT_EQ(sweep::describe_input(d->after), "4 bytes, sha256 " + sweep::sha256_hex("1\n2\n").substr(0, 16));

    auto changed = after;
    changed.study["base"]["speed"] = 2;
    d = sweep::identity_difference(before, changed);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->kind, sweep::IdentityDifference::Kind::study);
    EXPECT_EQ(d->detail, "replace /base/speed");

    changed.model_version = "3";
    d = sweep::identity_difference(before, changed);
    ASSERT_TRUE(d);
    EXPECT_EQ(d->kind, sweep::IdentityDifference::Kind::model);
    EXPECT_EQ(d->detail, "file-reader 2");

    auto fewer = before;
    fewer.inputs.clear();
    d = sweep::identity_difference(fewer, before);
    ASSERT_TRUE(d);
    EXPECT_EQ(sweep::describe_input(d->before), "not read");
}

}  // namespace
