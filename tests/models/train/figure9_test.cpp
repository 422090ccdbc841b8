// Validation against Figure 9 of FRA/ORD-76/278: the Figure 8 deck is imported with the train-deck
// importer, run through the model, and every `impact` value of tests/data/train/figure9.csv is
// compared with the table OUTP prints at the same time.
#include <gtest/gtest.h>

#include "run_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "models/train/importer.hpp"
#include "models/train/input.hpp"
#include "models/train/plugin.hpp"
#include "models/train/simulation.hpp"

namespace {

using namespace sweep::models::train;

const std::string data_dir = SWEEP_TEST_DATA_DIR "/train";

struct Row {
    double t_s = 0;
    std::string quantity;  // "P(6)", "abs:FD(6)"
    std::string group;
    double value = 0;
    std::string note;
};

std::vector<Row> read_figure9() {
    std::ifstream in(data_dir + "/figure9.csv");
    std::vector<Row> rows;
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header) {
            header = false;
            continue;
        }
        std::vector<std::string> f;
        std::string cell;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) {
                f.push_back(cell);
                cell.clear();
            } else cell += c;
        }
        f.push_back(cell);
        rows.push_back(Row{std::stod(f.at(0)), f.at(1), f.at(2), std::stod(f.at(4)), f.size() > 6 ? f[6] : ""});
    }
    return rows;
}

struct Figure8Run {
    Problem problem;
    Simulation sim;
};

const Figure8Run& figure8_run() {
    static const Figure8Run run = [] {
        const auto study = import_deck(data_dir + "/figure8_deck.dat");
        Figure8Run r;
        r.problem = parse_problem(study.at("base"));
        SimulationOptions options;
        options.record_prints = true;
        r.sim = simulate(r.problem, options);
        return r;
    }();
    return run;
}

double computed(const Row& row) {
    const Figure8Run& run = figure8_run();
    std::string q = row.quantity;
    const bool magnitude = q.rfind("abs:", 0) == 0;
    if (magnitude) q = q.substr(4);
    const auto paren = q.find('(');
    const std::string name = q.substr(0, paren);
    const int index = std::stoi(q.substr(paren + 1));
    for (const auto& rec : run.sim.prints) {
        if (std::abs(rec.t_s - row.t_s) < 1e-6) {
            const double v = printed_value(rec, run.problem.dof, static_cast<int>(run.problem.cars.size()), name, index);
            return magnitude ? std::abs(v) : v;
        }
    }
    return std::nan("");
}

// The tight tolerance of the issue: Figure 9 prints F12.5 (half a unit of the last digit is 5e-6)
// from IBM 360 single precision (24-bit hexadecimal mantissa, truncating: about 1e-6 relative per
// operation); max(2e-5 relative, 1.5e-5 absolute) covers both for a double-precision port that
// follows the same call sequence.
bool tight(double got, double ref) { return std::abs(got - ref) <= std::max(2e-5 * std::abs(ref), 1.5e-5); }

// The loose bound: 1 % of the value, but never finer than the print resolution (half a unit of the
// fifth decimal), since values such as RD(5) = -0.00003 are printed with one significant digit.
bool within_one_percent(double got, double ref) {
    return std::abs(got - ref) <= std::max(0.01 * std::abs(ref), 5e-6);
}

// Every impact value outside the tight tolerance, with the reason. Key: "t quantity".
const std::map<std::string, std::string>& known_deviations() {
    static const std::map<std::string, std::string> m = {
        // published -0.09854 (sign repaired), we get -0.098567: IBM single precision; P(5) is ES/2 times the
        // difference of two car positions of 1.69 in, so a 1e-7 in truncation is 4e-6 kips per step.
        {"0.0080 P(5)", "IBM single precision (small force from a difference of large positions)"},
        // published -5.22660, we get -5.23664: two digits differ, 0.19 %: OCR digits (3->2, 4->0).
        {"0.0120 DX(6)", "OCR digits (5.23664 read as 5.22660)"},
        // published -0.33550, we get -0.335440: single precision, as P(5) at 0.008.
        {"0.0120 P(5)", "IBM single precision (small force from a difference of large positions)"},
        // published 10.78134, we get 10.78075 (5e-5 relative): the lading stick/slip test of HFORCE on the
        // lagged acceleration decides the friction force; single-precision sensitive.
        {"0.0200 FL(5)", "IBM single precision (HFORCE stick test on a lagged acceleration)"},
        // published -2.63072, we get -2.630647 (2.8e-5 relative).
        {"0.0240 P(5)", "IBM single precision (small force from a difference of large positions)"},
        // published -9.62967 (garbled text -0.0062967), we get -9.629931 (2.7e-5 relative).
        {"0.0360 P(5)", "IBM single precision; the printed text is garbled (reading uncertain)"},
        // published 59.52481 (a digit lost by the OCR), we get 59.52631 (2.5e-5 relative).
        {"0.0360 FL(5)", "IBM single precision; OCR digit repaired"},
        // t = 0.040: the box car after 0.04 s of impact; 2.3-2.7e-5 relative, accumulated single precision.
        {"0.0400 X(6)", "IBM single precision (accumulated over 10 double steps)"},
        {"0.0400 DX(6)", "IBM single precision (accumulated over 10 double steps)"},
        {"0.0400 XL(6)", "IBM single precision (empty box car: lading state = body state)"},
        {"0.0400 DXL(6)", "IBM single precision (empty box car: lading state = body state)"},
        {"0.0400 FT(5)", "IBM single precision (accumulated over 10 double steps)"},
        // published -0.03735, we get -0.037549 (prints -0.03755): one digit, OCR 5->3.
        {"0.0400 RD(5)", "OCR digit (-0.03755 read as -0.03735)"},
    };
    return m;
}

std::string key(const Row& row) {
    std::ostringstream k;
    k.setf(std::ios::fixed);
    k.precision(4);
    k << row.t_s << " " << row.quantity;
    return k.str();
}

TEST(TrainFigure9, TheReferenceHas107ImpactValues) {
    const auto rows = read_figure9();
    EXPECT_EQ(std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.group == "impact"; }), 107);
}

TEST(TrainFigure9, RunsCleanlyAndPrintsEveryFourMilliseconds) {
    const Figure8Run& run = figure8_run();
    EXPECT_EQ(run.sim.rkgs.status, RkgsStatus::ok);
    ASSERT_EQ(run.sim.prints.size(), 11u);  // T = 0, 0.004, ..., 0.040 as Figure 9
    for (std::size_t k = 0; k < run.sim.prints.size(); ++k) {
        EXPECT_NEAR(run.sim.prints[k].t_s, 0.004 * static_cast<double>(k), 1e-9);
        EXPECT_EQ(run.sim.prints[k].ihlf, 0);  // Figure 9: IHLF = 0 on every print
    }
}

TEST(TrainFigure9, ImpactValuesAgreeWithTheReport) {
    int agree = 0;
    int total = 0;
    for (const Row& row : read_figure9()) {
        if (row.group != "impact") continue;
        ++total;
        const double got = computed(row);
        const bool known = known_deviations().count(key(row)) > 0;
        EXPECT_TRUE(within_one_percent(got, row.value)) << key(row) << ": published " << row.value << ", got " << got;
        if (tight(got, row.value)) {
            ++agree;
        } else {
            EXPECT_TRUE(known) << key(row) << ": published " << row.value << ", got " << got
                               << " is outside max(2e-5 rel, 1.5e-5 abs) and not a listed deviation";
        }
    }
    EXPECT_EQ(total, 107);
    EXPECT_GE(agree, 90);
    // Every listed deviation is a row of the table (a stale key would hide nothing, but say so).
    EXPECT_EQ(agree + static_cast<int>(known_deviations().size()), total)
        << "the list of known deviations no longer matches: update it";
}

// Spot values quoted in the reading notes, checked on their own so a regression names them.
TEST(TrainFigure9, ImpactedCouplerForceHistory) {
    const Figure8Run& run = figure8_run();
    const auto p6 = [&](std::size_t k) { return run.sim.prints[k].forces.p[6]; };
    EXPECT_NEAR(p6(2), -67.0466, 0.0005);     // printed -67.04620 (single precision)
    EXPECT_NEAR(p6(3), -99.87866, 0.002);     // printed -99.87866
    EXPECT_NEAR(p6(10), -1059.80566, 0.02);   // printed "-105.80566": a digit lost by the OCR
}

TEST(TrainFigure9, ModelRunOfTheImportedStudyMatchesTheDirectRun) {
    // The importer's study, run through the engine interface, gives the peak the direct run saw.
    const auto study = import_deck(data_dir + "/figure8_deck.dat");
    const auto model = sweep::models::make_train_model();
    model->check(study.at("base"));
    const sweep::RunResult result = model->run(study.at("base"), sweep::RunContext{});
    ASSERT_TRUE(result.ok()) << result.message;
    const Figure8Run& run = figure8_run();
    const double peak = sweep::testing::required_scalar(*model, result, "impacted_coupler_peak_buff_force_kips");
    EXPECT_EQ(peak, run.sim.couplers[4].buff.value);
    EXPECT_LT(peak, -1059.8);  // at least the printed value at T = 0.040 (the last, largest)
}

}  // namespace
