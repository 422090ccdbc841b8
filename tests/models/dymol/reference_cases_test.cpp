// Validation: the two reference decks of the DYMOL reading notes, run through the dymol-deck importer
// and the model. Expected values: tests/data/dymol/reference_cases.csv (see its header for the
// citation: output of a double-precision rebuild of the listing of TTI Research Report 164-2).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "models/dymol/importer.hpp"
#include "models/dymol/plugin.hpp"
#include "test_support.hpp"

namespace {

struct Expected {
    std::string quantity, wheel;
    double value;
};

std::vector<Expected> expected_for(const std::string& name) {
    std::ifstream in(dymol_test::data_dir() / "reference_cases.csv");
    std::vector<Expected> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::stringstream row(line);
        std::string c, q, w, v;
        std::getline(row, c, ',');
        std::getline(row, q, ',');
        std::getline(row, w, ',');
        std::getline(row, v, ',');
        if (c == name) out.push_back({q, w, std::stod(v)});
    }
    return out;
}

// The reference figures are printed rounded (loads to 0.01 lb, times to 1e-6 s, Maysmeter to 1e-4
// in). A faithful port matches the unrounded numbers to ~1e-6 relative; the comparison is therefore
// |ours - printed| <= max(1e-6 * |printed|, half a unit of the last printed digit).
double allowed(const Expected& e) {
    double half_unit = 0.005;                              // loads, 0.01 lb printed
    if (e.quantity == "peak_time_s") half_unit = 0.5e-6;   // 1e-6 s printed
    if (e.quantity == "maysmeter_in") half_unit = 0.5e-4;  // 1e-4 in printed
    if (e.quantity == "steps" || e.quantity == "output_steps" || e.quantity == "max_passes") return 0.0;
    return std::max(1e-6 * std::abs(e.value), half_unit);
}

void check_case(const std::string& name, const std::string& deck) {
    const auto study = sweep::models::dymol::deck_study(dymol_test::data_dir() / deck);
    const auto model = sweep::models::make_dymol_model();
    const auto& input = study.at("base");
    ASSERT_NO_THROW(model->check(input));
    const auto result = model->run(input, {});
    ASSERT_TRUE(result.ok()) << result.message;
    const auto out = dymol_test::scalars(result);
    const auto expected = expected_for(name);
    ASSERT_FALSE(expected.empty());
    for (const auto& e : expected) {
        std::string column = e.quantity;
        if (!e.wheel.empty()) {
            const auto unit = column.substr(column.rfind('_'));
            column = column.substr(0, column.rfind('_')) + "_" + e.wheel + unit;
        }
        ASSERT_TRUE(out.count(column)) << column;
        EXPECT_NEAR(out.at(column), e.value, allowed(e)) << name << " " << column;
    }
}

TEST(DymolReference, Crossing30mph) { check_case("crossing_30mph", "crossing_30mph_deck.dat"); }
TEST(DymolReference, Bumps20mph) { check_case("bumps_20mph", "bumps_20mph_deck.dat"); }

}  // namespace
