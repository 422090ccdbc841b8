// Every input the fuzzers once crashed on (tests/data/fuzz/regressions/<target>/NAME) fed to the
// same entry point, with the outcome it must now have (NAME.expected: "ok" or the exact error).
// Runs in the normal build and, under scripts/sanitize, with ASan and UBSan watching.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "entry.hpp"

namespace {
namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string trim_newline(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return text;
}

// Feeds every regression input of `target` to `entry`; returns how many there were.
template <class Entry>
int replay(const std::string& target, Entry entry) {
    const fs::path dir = fs::path(SWEEP_FUZZ_DATA_DIR) / "regressions" / target;
    int count = 0;
    if (!fs::is_directory(dir)) return count;
    for (const auto& item : fs::directory_iterator(dir)) {
        const fs::path input = item.path();
        if (input.extension() == ".expected") continue;
        SCOPED_TRACE(input.string());
        ++count;
        fs::path expected_file = input;
        expected_file += ".expected";
        if (!fs::exists(expected_file)) {
            ADD_FAILURE() << "every regression input needs its .expected outcome";
            continue;
        }
        EXPECT_EQ(entry(slurp(input)), trim_newline(slurp(expected_file)));
    }
    return count;
}

TEST(FuzzRegression, Study) {
    if (replay("study", [](const std::string& s) { return sweep::fuzz::study(s); }) == 0) GTEST_SKIP() << "no regression inputs";
}

TEST(FuzzRegression, Importers) {
    int count = 0;
    for (const char* name : {"train-deck", "dymol-deck", "obs78b-vehicle", "obs78b-terrain"}) {
        count += replay(name, [&](const std::string& s) { return sweep::fuzz::importer(name, s); });
    }
    if (count == 0) GTEST_SKIP() << "no regression inputs";
}

TEST(FuzzRegression, Results) {
    if (replay("results", [](const std::string& s) { return sweep::fuzz::results(s); }) == 0) GTEST_SKIP() << "no regression inputs";
}

// The entry points themselves: a good input is accepted and a bad one comes back as its message,
// so a regression that passes is not passing because the entry swallows everything.
TEST(FuzzEntry, AcceptsGoodAndReportsBad) {
    const fs::path configs = fs::path(SWEEP_SOURCE_DIR) / "configs";
    EXPECT_EQ(sweep::fuzz::study(slurp(configs / "train-impact-speed-consist.json")), "ok");
    EXPECT_EQ(sweep::fuzz::study("[]").rfind(configs.string() + "/fuzz.json: ", 0), 0u);
    const fs::path deck = fs::path(SWEEP_SOURCE_DIR) / "tests" / "data" / "train" / "figure8_deck.dat";
    EXPECT_EQ(sweep::fuzz::importer("train-deck", slurp(deck)), "ok");
    EXPECT_NE(sweep::fuzz::importer("train-deck", "garbage\n"), "ok");
    EXPECT_EQ(sweep::fuzz::results("not hdf5"),
              "INPUT: cannot open as an HDF5 file (missing, unreadable or not HDF5)");
    EXPECT_THROW(sweep::fuzz::importer("no-such-importer", ""), std::invalid_argument);
}

}  // namespace
