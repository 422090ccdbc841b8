// Bad DYMOL input is rejected with a message naming the field (asserted verbatim).
#include <gtest/gtest.h>

#include "models/dymol/declarations.hpp"
#include "models/dymol/input.hpp"
#include "models/dymol/plugin.hpp"
#include "sweep/error.hpp"
#include "sweep/input_declarations.hpp"
#include "test_support.hpp"

namespace {

std::string rejection(const nlohmann::json& input) {
    try {
        sweep::models::make_dymol_model()->check(input);
    } catch (const sweep::InputError& e) {
        return e.what();
    }
    return "(accepted)";
}

nlohmann::json with(const std::string& pointer, const nlohmann::json& value) {
    auto input = dymol_test::truck_input();
    input[nlohmann::json::json_pointer(pointer)] = value;
    return input;
}

TEST(DymolInput, TheTruckIsValid) { EXPECT_EQ(rejection(dymol_test::truck_input()), "(accepted)"); }

TEST(DymolInput, NegativeMassesAreRejected) {
    EXPECT_EQ(rejection(with("/vehicle/front/assembly_weight_lb", -1200.0)),
              "/vehicle/front/assembly_weight_lb: value -1200 out of range (expected a number > 0)");
    EXPECT_EQ(rejection(with("/pavement/rear/left/vibrating_weight_lb", -300.0)),
              "/pavement/rear/left/vibrating_weight_lb: value -300 out of range (expected a number > 0)");
    EXPECT_EQ(rejection(with("/vehicle/rear/right/static_load_lb", 0.0)),
              "/vehicle/rear/right/static_load_lb: value 0 out of range (expected a number > 0)");
    // A body weight over an axle that is not positive is a negative body mass too.
    EXPECT_EQ(rejection(with("/vehicle/front/assembly_weight_lb", 10200.0)),
              "/vehicle/front/assembly_weight_lb: value 10200 out of range (expected a number < 10200, the axle's "
              "static load: the body weight over it must be > 0)");
}

TEST(DymolInput, ZeroSpeedAndSpacingAreRejected) {
    EXPECT_EQ(rejection(with("/speed_mph", 0.0)), "/speed_mph: value 0 out of range (expected a number > 0)");
    EXPECT_EQ(rejection(with("/profile/spacing_in", 0.0)),
              "/profile/spacing_in: value 0 out of range (expected a number > 0)");
    EXPECT_EQ(rejection(with("/speed_mph", "fast")), "/speed_mph: expected a number > 0, got a string");
}

TEST(DymolInput, NegativeCrossingLengthsAreRejected) {
    auto input = dymol_test::truck_input();
    input["crossing"] = {{"approach_length_in", 200.0}, {"departure_length_in", 300.0}, {"middle_length_in", 56.0},
                         {"ramp_length_in", -36.0}};
    EXPECT_EQ(rejection(input), "/crossing/ramp_length_in: value -36 out of range (expected a number >= 0)");
    input["crossing"]["ramp_length_in"] = 36.0;
    input["crossing"]["exit_flangeway_width_in"] = -2.5;
    EXPECT_EQ(rejection(input), "/crossing/exit_flangeway_width_in: value -2.5 out of range (expected a number >= 0)");
    input["crossing"].erase("exit_flangeway_width_in");
    input["crossing"]["approach_length_in"] = -1.0;
    EXPECT_EQ(rejection(input), "/crossing/approach_length_in: value -1 out of range (expected a number >= 0)");
    input["crossing"].erase("approach_length_in");
    EXPECT_EQ(rejection(input),
              "/crossing/approach_length_in: missing required field (expected a number >= 0)");
}

TEST(DymolInput, TyposAndMissingFields) {
    auto input = dymol_test::truck_input();
    input["crossing"] = {{"approach_length_in", 200.0}, {"departure_length_in", 300.0}, {"middle_length_in", 56.0},
                         {"ramp_rise_inch", 2.0}};
    EXPECT_EQ(rejection(input), "/crossing/ramp_rise_inch: unknown field \"ramp_rise_inch\" (did you mean \"ramp_rise_in\"?)");
    auto no_length = dymol_test::truck_input();
    no_length["profile"].erase("length_in");
    EXPECT_EQ(rejection(no_length),
              "/profile/length_in: missing required field (expected a number > 0: the profile length is needed when "
              "there is no crossing and no measured profile)");
    EXPECT_EQ(rejection(with("/bumps", {{"start_in", 0.0}, {"height_in", 0.5}, {"width_in", 36.0}})),
              "/bumps/start_in: value 0 out of range (expected a number > 0)");
    EXPECT_EQ(rejection(with("/solver/max_passes", 0)), "/solver/max_passes: value 0 out of range (expected an integer in [1, 10000])");
    EXPECT_EQ(rejection(with("/profile/measured", {{"file", "road.dat"}})),
              "/profile/measured/format: cannot tell the format from the extension \".dat\" (expected \"csv\" or \"hdf5\")");
}

TEST(DymolInput, DeclaredPathsCoverTheInput) {
    // Every leaf of a full input is declared, so the engine's study validation accepts it.
    const auto model = sweep::models::make_dymol_model();
    std::set<std::string> declared;
    for (const auto& d : model->parameters()) declared.insert(d.path);
    auto input = dymol_test::truck_input();
    input["crossing"] = {{"approach_length_in", 200.0}, {"departure_length_in", 300.0}, {"middle_length_in", 56.0},
                         {"exit_rail_height_in", 0.5}};
    input["bumps"] = {{"start_in", 1.0}, {"height_in", 0.5}, {"width_in", 36.0}, {"spacing_in", 36.0}, {"count", 4}};
    input["profile"]["measured"] = {{"file", "a.csv"}, {"format", "csv"}, {"scale", 1.0}, {"base_dir", "/"}};
    input["solver"] = {{"tolerance", 0.01}, {"max_passes", 31}, {"max_unconverged_steps", 1}};
    input["output_every_steps"] = 2;
    input["vehicle"]["pitch_inertia_factor"] = 1.0;
    input["vehicle"]["roll_inertia_factor"] = 1.0;
    const auto flat = input.flatten();
    for (const auto& [pointer, unused] : flat.items()) {
        std::string path = pointer.substr(1);
        std::replace(path.begin(), path.end(), '/', '.');
        EXPECT_TRUE(declared.count(path)) << path;
    }
}

}  // namespace

// The model reads its input through its declarations: every field it reads is declared (a read of
// an undeclared one throws std::logic_error), and the truck with a crossing, bumps and a measured
// profile reads every declared field.
TEST(DymolInput, ReadsEveryDeclaredFieldThroughItsDeclaration) {
    const sweep::InputDeclarations decls(sweep::models::dymol::declared_parameters(), true);
    auto input = dymol_test::truck_input();
    input["crossing"] = {{"approach_length_in", 200.0}, {"departure_length_in", 300.0}, {"middle_length_in", 56.0}};
    input["bumps"] = {{"start_in", 100.0}, {"height_in", 1.0}, {"width_in", 24.0}};
    input["profile"]["measured"] = {{"file", "road.csv"}, {"base_dir", "profiles"}};
    sweep::models::dymol::parse_params(decls.view(input));
    EXPECT_EQ(decls.unread(), std::vector<std::string>{});
}
