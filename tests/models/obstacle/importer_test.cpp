// `sweep import obs78b-vehicle`: the reconstructed M151 file and the M60A1 proposal in the
// Table III.A.1 fixed format read back into the vehicle JSON of configs/vehicles.
#include <gtest/gtest.h>

#include "models/obstacle/importer.hpp"
#include "models/obstacle/plugin.hpp"
#include "test_support.hpp"

namespace so = sweep::models::obstacle;

namespace {

std::string data(const std::string& name) { return std::string(SWEEP_TEST_DATA_DIR) + "/obstacle/" + name; }

// The physics fields of a vehicle JSON (title, labels and notes aside).
nlohmann::json physics(nlohmann::json v) {
    for (const char* k : {"title", "label", "source", "notes"}) v.erase(k);
    for (auto& s : v["supports"]) s.erase("name");
    if (v.contains("spridlers"))
        for (auto& s : v["spridlers"]) s.erase("name");
    return v;
}

}  // namespace

TEST(Obs78bVehicleImporter, ReadsTheReconstructedM151File) {
    const nlohmann::json v = so::read_obs78b_vehicle_file(data("m151_vehicle_reconstructed.dat"));
    EXPECT_EQ(v["title"], "M151A2 - 4X4");
    EXPECT_EQ(physics(v), physics(obstacle_test::vehicle_json("m151")));
}

TEST(Obs78bVehicleImporter, ReadsTheM60A1ProposalWithSpridlers) {
    const nlohmann::json v = so::read_obs78b_vehicle_file(data("m60a1_vehicle_proposed.dat"));
    EXPECT_EQ(v["type"], "tracked");
    EXPECT_EQ(v["track"], "flexible");
    EXPECT_EQ(physics(v), physics(obstacle_test::vehicle_json("m60a1")));
}

TEST(Obs78bVehicleImporter, TheImportedVehicleRunsLikeTheShippedOne) {
    const auto model = sweep::models::make_obstacle_model();
    const nlohmann::json imported = so::read_obs78b_vehicle_file(data("m151_vehicle_reconstructed.dat"));
    const auto a = model->run(obstacle_test::run_input(imported, 15.75, 142.0, 29.88), {});
    const auto b = model->run(obstacle_test::run_input(obstacle_test::vehicle_json("m151"), 15.75, 142.0, 29.88), {});
    ASSERT_TRUE(a.ok());
    ASSERT_EQ(a.scalars.size(), b.scalars.size());
    for (std::size_t i = 0; i < a.scalars.size(); ++i) EXPECT_EQ(a.scalars[i].value, b.scalars[i].value) << i;
}

TEST(Obs78bVehicleImporter, FixedFormatRules) {
    // F7.2 without a decimal point has two implied decimals; blank fields are 0
    const std::string text =
        "TEST VEHICLE\n 1 2 1 0\n   1800      0\n 0 0\n 1 0 1 0\n 1 0 1 0\n  14.00  14.00\n 113.00  28.00\n\n\n\n"
        "1340.001060.00\n  25.00\n  56.00  30.00\n 500.00\n 2 0\n 132.00  17.00   0.00  18.00\n";
    const nlohmann::json v = so::read_obs78b_vehicle(text, "t.dat");
    EXPECT_DOUBLE_EQ(v["hitch_height_in"].get<double>(), 18.0);
    EXPECT_EQ(v["supports"][0]["powered"], true);
    EXPECT_FALSE(v["supports"][0].contains("bogie"));
    EXPECT_EQ(v["bottom_profile"].size(), 2u);
}

TEST(Obs78bVehicleImporter, ErrorsNameTheFileAndLine) {
    auto error = [](const std::string& text) {
        try {
            so::read_obs78b_vehicle(text, "bad.dat");
        } catch (const sweep::FileInputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_EQ(error("JEEP\n x 2 1 0\n"),
              "bad.dat: line 2: expected an integer in columns 1-2 (format I2, NUNITS, NSUSP, NVEH, NFL), got \"x\"");
    EXPECT_EQ(error("JEEP\n 1 3 1 0\n"), "bad.dat: line 2: NSUSP = 3 (expected 2 for NUNITS = 1)");
    EXPECT_EQ(error("JEEP\n 1 2 1 0\n  18.00\n"), "bad.dat: line 4: unexpected end of file (expected SFLAG)");
    EXPECT_EQ(error("JEEP\n 1 2 1 0\n  18.0a\n"),
              "bad.dat: line 3: expected a number in columns 1-7 (format F7.2, REFHT1, HTCHF2), got \"18.0a\"");
}

TEST(Obs78bVehicleImporter, IsRegisteredWithTheModel) {
    bool found = false;
    for (const auto& i : sweep::models::make_obstacle_model()->importers()) found = found || i.name == "obs78b-vehicle";
    EXPECT_TRUE(found);
}
