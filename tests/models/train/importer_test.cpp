// The train-deck importer: the Figure 8 deck, multi-card arrays and bad decks.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "models/train/importer.hpp"
#include "models/train/input.hpp"
#include "models/train/plugin.hpp"
#include "sweep/error.hpp"

namespace {

using namespace sweep::models::train;

const std::string deck_file = SWEEP_TEST_DATA_DIR "/train/figure8_deck.dat";

std::string card(const std::vector<double>& values) {
    std::string s;
    for (double v : values) {
        char field[32];
        std::snprintf(field, sizeof field, "%10.3f", v);
        s += field;
    }
    return s + "\n";
}

TEST(TrainDeck, ReadsTheFigure8Deck) {
    const auto study = import_deck(deck_file);
    EXPECT_EQ(study.at("model"), "train");
    EXPECT_EQ(study.at("name"), "figure8_deck");
    EXPECT_TRUE(study.at("axes").empty());
    const auto& base = study.at("base");
    EXPECT_EQ(base.at("consist"),
              nlohmann::json({"deck-car-1", "deck-car-1", "deck-car-1", "deck-car-1", "deck-car-1", "deck-car-6"}));
    EXPECT_EQ(base.at("impacted_car"), 6);
    EXPECT_EQ(base.at("impact_speed_mph"), 12.0);
    EXPECT_EQ(base.at("options").at("degrees_of_freedom"), "lading");
    EXPECT_EQ(base.at("options").at("truck_friction"), "coulomb");
    EXPECT_EQ(base.at("options").at("impacted_end_coupled"), false);
    EXPECT_EQ(base.at("integration").at("t_end_s"), 0.04);
    EXPECT_EQ(base.at("integration").at("step_s"), 0.002);
    EXPECT_EQ(base.at("integration").at("accuracy"), 0.1);
    EXPECT_EQ(base.at("integration").at("print_step_s"), 0.004);
    const auto& box = base.at("car_types").at("deck-car-6");
    EXPECT_EQ(box.at("weight_kips"), 29.0);
    EXPECT_EQ(box.at("pitch_inertia_kip_in_s2"), 1370.0);
    EXPECT_EQ(box.at("truck_friction_force_kips"), 0.0);
    EXPECT_EQ(box.at("lading_friction_coeff"), 0.01);
    EXPECT_FALSE(box.contains("truck_horizontal_stiffness_kips_per_in"));  // IJK = 2: no THK card
    EXPECT_NO_THROW(sweep::models::make_train_model()->check(base));
}

TEST(TrainDeck, ImporterIsRegisteredByName) {
    const auto importers = sweep::models::make_train_model()->importers();
    ASSERT_EQ(importers.size(), 1u);
    EXPECT_EQ(importers[0].name, "train-deck");
    EXPECT_EQ(importers[0].read(deck_file), import_deck(deck_file));
}

TEST(TrainDeck, ArraysLongerThanEightContinueOnTheNextCard) {
    // NC = 10, IJK = 3 (truck cards, no lading cards): every array takes two cards (8 + 2).
    std::string deck = "   10    4    1    3    2    0\n" + card({5.0, 0.0, 1.0, 0.002, 0.1, 0.004, 0.008});
    const std::vector<std::string> names = {"W",  "WL",  "WT", "C",  "B",   "H",   "E",   "RMI", "UK",  "DK", "HL",
                                            "DST", "HCS", "TVK", "BK", "TST", "TF", "CVK", "CVF", "VCS", "THK", "THF"};
    for (std::size_t k = 0; k < names.size(); ++k) {
        std::vector<double> values;
        for (int i = 0; i < 10; ++i) values.push_back(static_cast<double>(k + 1) + 0.01 * i);
        deck += card({values.begin(), values.begin() + 8}) + card({values.begin() + 8, values.end()});
    }
    std::istringstream in(deck);
    const Deck d = parse_deck(in, "ten.dat");
    EXPECT_EQ(d.nc, 10);
    EXPECT_EQ(d.names, names);
    EXPECT_DOUBLE_EQ(d.arrays[21][9], 22.09);  // THF of car 10
    const auto study = deck_study(d, "ten");
    const auto& base = study.at("base");
    EXPECT_EQ(base.at("options").at("degrees_of_freedom"), "trucks");
    EXPECT_EQ(base.at("options").at("truck_friction"), "viscous");
    EXPECT_EQ(base.at("options").at("impacted_end_coupled"), true);
    EXPECT_EQ(base.at("consist").size(), 10u);
    EXPECT_DOUBLE_EQ(base.at("car_types").at("deck-car-10").at("truck_damping_kip_s_per_in").get<double>(), 17.09);
}

void expect_deck_error(const std::string& text, const std::string& pointer, const std::string& message) {
    std::istringstream in(text);
    try {
        parse_deck(in, "bad.dat");
        ADD_FAILURE() << "accepted; expected " << pointer << ": " << message;
    } catch (const sweep::FileInputError& e) {
        EXPECT_EQ(e.file(), "bad.dat");
        EXPECT_EQ(e.pointer(), pointer);
        EXPECT_EQ(e.message(), message);
    }
}

TEST(TrainDeck, BadDecksNameTheLine) {
    expect_deck_error("    1    2    0    2    1    0\n", "line 1", "NC = 1: expected at least 2 cars");
    expect_deck_error("    6    7    0    2    1    0\n", "line 1", "IM = 7: expected the first impacted car in [2, 6]");
    expect_deck_error("    6    6    0    5    1    0\n", "line 1", "IJK = 5: expected 1, 2, 3 or 4");
    expect_deck_error("6        6    0    2    1    0\n", "line 1",
                      "NC (field 1, columns 1-5): \"6\" is not right-justified (FORTRAN IV would read the trailing "
                      "blanks as zero digits)");
    expect_deck_error("    6    6    0    2    1    0\n      12.0       0.0      0.04     0 002\n", "line 2",
                      "PRMT(3) (field 4, columns 31-40): blank inside the number \"0 002\" (FORTRAN IV would read it "
                      "as a zero digit)");
    expect_deck_error("    6    6    0    2    1    0\n      12.0       0.0      0.04     0.00x\n", "line 2",
                      "PRMT(3) (field 4, columns 31-40): expected a number (F10.0), got \"0.00x\"");
}

TEST(TrainDeck, MissingCardNamesWhatWasExpected) {
    std::ifstream in(deck_file);
    std::string text, line;
    int n = 0;
    while (std::getline(in, line) && n < 23) {  // drop the last card (RLF)
        text += line + "\n";
        ++n;
    }
    expect_deck_error(text, "line 24", "missing card: expected the RLF card (8F10.0, 6 values)");
}

}  // namespace
