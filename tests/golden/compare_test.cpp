// The comparator on its own: it must report a one-ulp change of any stored value, a missing or extra
// case, output or series, a changed outcome, message, length or digest; and the text form must hold
// every bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "answer_file.hpp"
#include "compare.hpp"

namespace {

using golden::AnswerFile;
using golden::Difference;
using golden::Record;

const std::filesystem::path golden_dir = SWEEP_GOLDEN_DIR;

AnswerFile stored_file(const std::string& stem) {
    std::ifstream in(golden_dir / (stem + ".txt"), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return golden::parse(text.str(), stem + ".txt");
}

// A small file: one run with two scalars and a full and a digested series.
AnswerFile sample() {
    Record r;
    r.name = "run 0: speed=12";
    r.outcome = "ok";
    r.message = "";
    r.scalars = {{"peak_kips", -317.25, 0}, {"time_s", 0.1, 0}};
    r.series = {golden::full_series("x_in", {0.0, 1.5, -2.25}), golden::digest_series("v_in_per_s", {3.0, 4.0})};
    AnswerFile f;
    f.header = {"a test file"};
    f.records = {r};
    return golden::parse(golden::write(f), "sample.txt");  // with the line numbers of the text
}

double one_ulp(double v, bool up) { return std::nextafter(v, up ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity()); }

enum class Coverage { every_value, ends };  // ends: the first and last record; a series' first, middle, last value

// Perturbs each value in turn by one ulp (alternately up and down), compares, restores; every
// perturbation must give exactly one difference, at that value's line.
void expect_every_ulp_reported(AnswerFile& stored, const AnswerFile& current, Coverage coverage) {
    int checked = 0;
    auto check = [&](double& value, int line, const std::string& case_name) {
        if (std::isnan(value)) return;  // no neighbours (NaN to a number: SignOfZeroMattersButNotThatOfNan)
        const double kept = value;
        value = one_ulp(kept, checked % 2 == 0);
        const auto d = golden::compare(stored, current);
        ASSERT_EQ(d.size(), 1u) << case_name << " line " << line;
        EXPECT_EQ(d[0].line, line);
        EXPECT_EQ(d[0].case_name, case_name);
        value = kept;
        ++checked;
    };
    const bool all = coverage == Coverage::every_value;
    for (std::size_t k = 0; k < stored.records.size(); ++k) {
        if (!all && k != 0 && k + 1 != stored.records.size()) continue;
        Record& r = stored.records[k];
        for (golden::Scalar& s : r.scalars) check(s.value, s.line, r.name);
        for (golden::Series& s : r.series) {
            if (s.digest || s.values.empty()) continue;
            const std::size_t n = s.values.size();
            for (std::size_t i = 0; i < n; ++i)
                if (all || i == 0 || i == n / 2 || i == n - 1) check(s.values[i], s.line + 1 + static_cast<int>(i), r.name);
        }
    }
    EXPECT_GT(checked, 0);
}

TEST(GoldenFormat, EveryBitSurvivesTheText) {
    std::vector<double> values = {0.0, -0.0, 1.0, -1.0, 0.1, 1.0 / 3.0, 386.4, 17.6, 1e300, -1e-300,
                                  std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                                  std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::infinity(),
                                  -std::numeric_limits<double>::infinity()};
    std::mt19937_64 bits(20240229);
    while (values.size() < 20000) {
        const double v = std::bit_cast<double>(bits());
        if (!std::isnan(v)) values.push_back(v);
    }
    for (double v : values) {
        const std::string text = golden::format_value(v);
        EXPECT_TRUE(golden::same_value(golden::parse_value(text), v)) << text;
        for (bool up : {true, false}) {
            const double w = one_ulp(v, up);
            if (std::isinf(v) && !std::isinf(w)) continue;  // nextafter off infinity is finite: a different value anyway
            if (w != v || std::signbit(w) != std::signbit(v)) {
                EXPECT_NE(golden::format_value(w), text) << text;
            }
        }
    }
    EXPECT_EQ(golden::format_value(std::nan("")), "nan");
    EXPECT_TRUE(std::isnan(golden::parse_value("nan")));
    EXPECT_EQ(golden::format_value(-0.0), "-0");
}

TEST(GoldenCompare, OneUlpOfAnyValueOfTheM151LegacyFileIsReported) {
    AnswerFile stored = stored_file("obstacle-m151-legacy");
    ASSERT_EQ(stored.records.size(), 72u);
    const AnswerFile current = stored;
    ASSERT_TRUE(golden::compare(stored, current).empty());
    expect_every_ulp_reported(stored, current, Coverage::every_value);
}

TEST(GoldenCompare, OneUlpOfTheFirstAndLastRunOfEveryAnswerFileIsReported) {
    // Every scalar of the first and last case, and the first, middle and last value of their whole
    // series, in the other files.
    for (const char* stem : {"train-figure8-deck", "train-impact-speed-consist", "dymol-reference-decks",
                             "obstacle-m151-tight", "obstacle-m60a1-legacy", "obstacle-m60a1-tight"}) {
        SCOPED_TRACE(stem);
        AnswerFile stored = stored_file(stem);
        ASSERT_FALSE(stored.records.empty());
        const AnswerFile current = stored;
        expect_every_ulp_reported(stored, current, Coverage::ends);
    }
}

TEST(GoldenCompare, OneUlpInTheWrittenTextIsReportedWithFileCaseOutputAndBothValues) {
    const AnswerFile current = sample();
    AnswerFile edited = current;
    edited.records[0].scalars[1].value = one_ulp(0.1, true);
    const AnswerFile stored = golden::parse(golden::write(edited), "sample.txt");
    const auto d = golden::compare(stored, current);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(golden::report("sample.txt", d),
              "sample.txt:7: case run 0: speed=12: time_s: stored 0.10000000000000002 (0x1.999999999999bp-4), "
              "current 0.1 (0x1.999999999999ap-4)\n"
              "1 difference in sample.txt\n");
}

TEST(GoldenCompare, AChangedSeriesValueNamesItsIndexAndHowManyChanged) {
    const AnswerFile stored = sample();
    AnswerFile current = stored;
    current.records[0].series[0].values[1] = one_ulp(1.5, false);
    current.records[0].series[0].values[2] = 0.0;
    const auto d = golden::compare(stored, current);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].what, "series x_in[1] (2 of 3 values differ)");
    EXPECT_EQ(d[0].line, stored.records[0].series[0].line + 2);
    EXPECT_EQ(d[0].stored, "1.5 (0x1.8p+0)");
    EXPECT_EQ(d[0].current, "1.4999999999999998 (0x1.7ffffffffffffp+0)");
}

TEST(GoldenCompare, OneUlpInADigestedSeriesChangesTheDigest) {
    const AnswerFile stored = sample();
    AnswerFile current = stored;
    current.records[0].series[1] = golden::digest_series("v_in_per_s", {3.0, one_ulp(4.0, true)});
    const auto d = golden::compare(stored, current);
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].what, "series v_in_per_s (digest)");
    EXPECT_NE(d[0].stored, d[0].current);
}

TEST(GoldenCompare, SignOfZeroMattersButNotThatOfNan) {
    EXPECT_FALSE(golden::same_value(0.0, -0.0));
    EXPECT_TRUE(golden::same_value(std::nan(""), -std::nan("")));
    EXPECT_FALSE(golden::same_value(std::nan(""), 0.0));
    EXPECT_FALSE(golden::same_value(1.0, std::nan("")));
}

TEST(GoldenCompare, MissingAndExtraCasesAreReported) {
    const AnswerFile stored = sample();
    AnswerFile current = stored;
    current.records[0].name = "run 0: speed=13";
    const auto d = golden::compare(stored, current);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].case_name, "run 0: speed=12");
    EXPECT_EQ(d[0].current, "(not run any more)");
    EXPECT_EQ(d[1].case_name, "run 0: speed=13");
    EXPECT_EQ(d[1].stored, "(not in the answer file)");
}

TEST(GoldenCompare, MissingAndExtraOutputsAndSeriesAreReported) {
    const AnswerFile stored = sample();
    AnswerFile current = stored;
    current.records[0].scalars[0].name = "peak_force_kips";
    current.records[0].series.pop_back();
    current.records[0].series.push_back(golden::full_series("y_in", {1.0}));
    const auto d = golden::compare(stored, current);
    ASSERT_EQ(d.size(), 4u);
    EXPECT_EQ(d[0].what, "peak_kips");
    EXPECT_EQ(d[0].current, "(no such output)");
    EXPECT_EQ(d[1].what, "peak_force_kips");
    EXPECT_EQ(d[1].stored, "(not in the answer file)");
    EXPECT_EQ(d[2].what, "series v_in_per_s");
    EXPECT_EQ(d[2].current, "(no such series)");
    EXPECT_EQ(d[3].what, "series y_in");
}

TEST(GoldenCompare, OutcomeMessageAndLengthChangesAreReported) {
    const AnswerFile stored = sample();
    AnswerFile current = stored;
    current.records[0].outcome = "flagged";
    current.records[0].message = "EQSOL CANNOT SOLVE";
    current.records[0].series[0].values.push_back(3.0);
    const auto d = golden::compare(stored, current);
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(golden::report("s.txt", d, 2),
              "s.txt:4: case run 0: speed=12: outcome: stored ok, current flagged\n"
              "s.txt:5: case run 0: speed=12: message: stored \"\", current \"EQSOL CANNOT SOLVE\"\n"
              "3 differences in s.txt (first 2 shown)\n");
    EXPECT_EQ(d[2].what, "series x_in length");
}

TEST(GoldenParse, MalformedTextNamesTheFileAndLine) {
    auto error_of = [](const std::string& text) {
        try {
            golden::parse(text, "f.txt");
        } catch (const std::runtime_error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(error_of("outcome ok\n"), "f.txt:1: expected 'case <name>' before 'outcome ok'");
    EXPECT_EQ(error_of("case a\nx 1.5e\n"), "f.txt:2: expected a number, got '1.5e'");
    EXPECT_EQ(error_of("case a\nx\n"), "f.txt:2: expected '<output name> <value>', got 'x'");
    EXPECT_EQ(error_of("case a\nseries s 2\n1\n"), "f.txt:3: series s ends after 1 of 2 values");
    EXPECT_EQ(error_of("case a\ndigest s 2 12ab\n"), "f.txt:2: expected a 16-digit hex digest, got '12ab'");
    EXPECT_EQ(error_of("case a\nmessage oops\n"), "f.txt:2: expected a JSON string after 'message'");
    EXPECT_EQ(error_of("case a\n# late\n"), "f.txt:2: comment lines belong in the header, before the first case");
}

}  // namespace
