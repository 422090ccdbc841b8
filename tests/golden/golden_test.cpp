// The golden test: every reference run of every model against its answer file, bit for bit.
//
//   golden_test                    compare (ctest -L golden)
//   golden_test --update           rewrite the answer files from the current outputs
//   golden_test --golden-dir DIR   read (or write) the answer files in DIR instead of tests/golden/data
//   golden_test --whole-histories  every series whole, none as a digest (to find the value behind a
//                                  changed digest: README.md)
#include <gtest/gtest.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "cases.hpp"
#include "compare.hpp"
#include "models/register_all.hpp"
#include "sweep/registry.hpp"

namespace {

namespace fs = std::filesystem;

bool update_mode = false;
bool whole_histories = false;
fs::path golden_dir = SWEEP_GOLDEN_DIR;

const sweep::Registry& registry() {
    static const sweep::Registry r(sweep::models::all_models());
    return r;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The current outputs of an answer set; each case also run without its histories, which must not
// change its outcome, message or scalars.
golden::AnswerFile current_outputs(const sweep::Model& model, const golden::AnswerSet& set) {
    golden::AnswerFile file;
    file.header = set.header;
    for (const golden::Case& c : set.cases) {
        const golden::Histories histories = whole_histories ? golden::Histories::full : c.histories;
        const sweep::RunResult with = golden::run_like_the_engine(model, c.input, true);
        const sweep::RunResult without = golden::run_like_the_engine(model, c.input, false);
        golden::Record record = golden::record_of(model, with, c.name, histories);
        golden::AnswerFile a, b;
        a.records.push_back(record);
        a.records.back().series.clear();
        b.records.push_back(golden::record_of(model, without, c.name, histories));
        const auto changed = golden::compare(a, b);
        EXPECT_TRUE(changed.empty()) << "asking for histories changed the outputs:\n"
                                     << golden::report("(with series -> without)", changed);
        file.records.push_back(std::move(record));
    }
    return file;
}

void check_answer_set(const std::string& stem) {
    std::shared_ptr<const sweep::Model> model;
    for (const char* name : {"train", "dymol", "obstacle"})
        if (stem.rfind(name, 0) == 0) model = registry().find(name);
    if (!model) GTEST_SKIP() << "model of " << stem << " not built";
    const golden::AnswerSet set = golden::answer_set(stem, *model, SWEEP_SOURCE_DIR);
    const golden::AnswerFile current = current_outputs(*model, set);
    const fs::path file = golden_dir / (stem + ".txt");
    const std::string label = "tests/golden/data/" + stem + ".txt";
    const std::string text = golden::write(current);
    if (update_mode) {
        ASSERT_FALSE(::testing::Test::HasFailure()) << "not written: " << file.string();
        if (fs::exists(file) && read_text(file) == text) {
            std::cout << "unchanged " << file.string() << "\n";
            return;
        }
        fs::create_directories(golden_dir);
        std::ofstream out(file, std::ios::binary);
        out << text;
        out.close();
        ASSERT_TRUE(out) << "cannot write " << file.string();
        std::cout << "wrote " << file.string() << " (" << current.records.size() << " cases)\n";
        return;
    }
    ASSERT_TRUE(fs::exists(file)) << "no answer file " << file.string() << ": run scripts/golden --update";
    const golden::AnswerFile stored = golden::parse(read_text(file), label);
    // The written text of the current outputs reads back to them: what --update would store is exact.
    const auto round_trip = golden::compare(golden::parse(text, "(current)"), current);
    ASSERT_TRUE(round_trip.empty()) << golden::report("(current, written and read back)", round_trip);
    const auto differences = golden::compare(stored, current);
    EXPECT_TRUE(differences.empty()) << golden::report(label, differences)
                                     << "If the change of numbers is intended: scripts/golden --update, and say so"
                                        " and why in the commit message.";
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, MatchesItsAnswerFile) { check_answer_set(GetParam()); }

// One test per answer file, named after it (ctest: AnswerFiles/Golden.MatchesItsAnswerFile/obstacle_m151_legacy).
INSTANTIATE_TEST_SUITE_P(AnswerFiles, Golden, ::testing::ValuesIn(golden::answer_set_stems()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                             std::string name = param_info.param;
                             for (char& c : name)
                                 if (c == '-') c = '_';
                             return name;
                         });

}  // namespace

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--update") {
            update_mode = true;
        } else if (arg == "--whole-histories") {
            whole_histories = true;
        } else if (arg == "--golden-dir" && i + 1 < argc) {
            golden_dir = argv[++i];
        } else {
            std::cerr << "golden_test: unknown argument " << arg << " (expected --update, --whole-histories, --golden-dir DIR)\n";
            return 2;
        }
    }
    return RUN_ALL_TESTS();
}
