// The dymol-deck importer: Fortran fixed-field reading, both reference decks, several cases, errors.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "models/dymol/importer.hpp"
#include "models/dymol/plugin.hpp"
#include "sweep/error.hpp"
#include "test_support.hpp"

namespace {

using namespace sweep::models::dymol;

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(DymolDeck, CrossingDeckBecomesAStudy) {
    const auto study = deck_study(dymol_test::data_dir() / "crossing_30mph_deck.dat");
    EXPECT_EQ(study.at("model"), "dymol");
    EXPECT_EQ(study.at("name"), "crossing_30mph_deck");
    const auto& base = study.at("base");
    EXPECT_EQ(base.at("title"), "GRADE CROSSING, X1(2) NEGATIVE, 30 MPH");
    EXPECT_EQ(base.at("vehicle").at("name"), "TWO-AXLE SINGLE-UNIT TRUCK 26.2K");
    EXPECT_EQ(base.at("vehicle").at("wheelbase_in"), 180.0);  // |X1(2)|
    EXPECT_EQ(base.at("vehicle").at("front").at("left").at("suspension_stiffness_lb_per_in"), 1600.0);
    EXPECT_EQ(base.at("vehicle").at("rear").at("right").at("static_load_lb"), 8200.0);
    EXPECT_EQ(base.at("pavement").at("rear").at("left").at("vibrating_weight_lb"), 300.0);
    EXPECT_EQ(base.at("crossing").at("middle_length_in"), 56.0);
    EXPECT_EQ(base.at("crossing").at("exit_flangeway_depth_in"), 1.5);
    EXPECT_EQ(base.at("crossing").at("ramp_toe_step_in"), 0.25);
    EXPECT_EQ(base.at("profile").at("length_in"), 750.0);  // NREC = 644/375 + 1 = 2 records of 750 points
    EXPECT_EQ(base.at("speed_mph"), 30.0);
    EXPECT_EQ(base.at("solver").at("tolerance"), 0.01);
    EXPECT_FALSE(base.contains("bumps"));
    EXPECT_NE(study.at("description").get<std::string>().find("X1(2) = -180 in read as a wheelbase of 180 in"), std::string::npos);
    ASSERT_EQ(study.at("axes").size(), 1u);
    EXPECT_EQ(study.at("axes")[0].at("cases").size(), 1u);
}

TEST(DymolDeck, BumpDeckHasFourBumps) {
    const auto base = deck_study(dymol_test::data_dir() / "bumps_20mph_deck.dat").at("base");
    EXPECT_FALSE(base.contains("crossing"));
    EXPECT_EQ(base.at("bumps"), (nlohmann::json{{"start_in", 200.0}, {"height_in", 0.5}, {"width_in", 36.0},
                                                {"spacing_in", 36.0}, {"count", 4}}));
    EXPECT_EQ(base.at("profile").at("length_in"), 750.0);  // NREC = 2 from card 1
    EXPECT_EQ(base.at("speed_mph"), 20.0);
}

// A deck with both reference cases one after the other: two runs, the second replacing the first
// (a null removes a field the first case had, as a JSON merge patch does).
TEST(DymolDeck, SeveralCasesInOneDeck) {
    const auto text = slurp(dymol_test::data_dir() / "bumps_20mph_deck.dat") + slurp(dymol_test::data_dir() / "crossing_30mph_deck.dat");
    const auto cases = read_deck(text, "two.dat");
    ASSERT_EQ(cases.size(), 2u);
    const auto dir = std::filesystem::temp_directory_path() / ("dymol_deck_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "two.dat") << text;
    const auto study = deck_study(dir / "two.dat");
    std::filesystem::remove_all(dir);
    const auto& entries = study.at("axes")[0].at("cases");
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_TRUE(entries[1].at("bumps").is_null());
    auto second = study.at("base");
    second.merge_patch(entries[1]);
    EXPECT_FALSE(second.contains("bumps"));
    const auto result = sweep::models::make_dymol_model()->run(second, {});
    ASSERT_TRUE(result.ok()) << result.message;
    // The crossing case's front-right peak (reference_cases.csv), to its printed 0.01 lb.
    EXPECT_NEAR(dymol_test::scalars(result).at("peak_load_1r_lb"), 8921.12, 0.005);
}

std::string deck_error(const std::string& text) {
    try {
        read_deck(text, "bad.dat");
    } catch (const sweep::FileInputError& e) {
        return e.what();
    }
    return "(accepted)";
}

TEST(DymolDeck, Errors) {
    const auto good = slurp(dymol_test::data_dir() / "bumps_20mph_deck.dat");
    std::string first_four_lines = good;
    std::size_t at = 0;
    for (int i = 0; i < 4; ++i) at = first_four_lines.find('\n', at) + 1;
    first_four_lines.resize(at);
    EXPECT_EQ(deck_error(first_four_lines),
              "bad.dat: line 5: unexpected end of deck (expected card 7)");
    std::string bad_speed = good;
    bad_speed.replace(bad_speed.rfind("      20.0"), 10, "    twenty");
    EXPECT_EQ(deck_error(bad_speed), "bad.dat: line 27: card 29, columns 1-10 (SPEED): expected a real number, got \"twenty\"");
    std::string natural = good;
    natural.replace(0, 20, "          " "         0");
    EXPECT_EQ(deck_error(natural),
              "bad.dat: line 1: card 1: NREC = 0 selects a natural profile on tape 10, which is not part of the card "
              "deck; convert it to CSV or HDF5 and give profile.measured.file");
    EXPECT_EQ(deck_error("\n\n"), "bad.dat: line 1: empty deck (expected cards 1-29 of at least one case)");
}

}  // namespace
