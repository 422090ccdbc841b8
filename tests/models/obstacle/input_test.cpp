// check(): bad vehicle data and bad obstacles are rejected with a message naming the field.
#include <gtest/gtest.h>

#include "models/obstacle/declarations.hpp"
#include "models/obstacle/plugin.hpp"
#include "sweep/input_declarations.hpp"
#include "test_support.hpp"

namespace {

// The InputError of check() for the M151 run input modified by `patch`, as "pointer: message".
template <class Patch>
std::string error_of(const std::string& vehicle, Patch patch) {
    nlohmann::json in = obstacle_test::run_input(obstacle_test::vehicle_json(vehicle), 3.15, 142.0, 5.88);
    patch(in);
    try {
        sweep::models::make_obstacle_model()->check(in);
    } catch (const sweep::InputError& e) {
        return e.what();
    }
    return "accepted";
}

}  // namespace

TEST(ObstacleInput, TheShippedInputsAreAccepted) {
    EXPECT_EQ(error_of("m151", [](auto&) {}), "accepted");
    EXPECT_EQ(error_of("m60a1", [](auto&) {}), "accepted");
}

TEST(ObstacleInput, SupportOutsideTheBody) {
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["supports"][0]["x_in"] = 140.0; }),
              "/vehicle/supports/0/x_in: support lies outside the body (expected x_in in [0, 132], the bottom profile and hitch)");
}

TEST(ObstacleInput, NegativeRadius) {
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["supports"][1]["radius_in"] = -14.0; }),
              "/vehicle/supports/1/radius_in: value -14 out of range (expected a number > 0)");
    EXPECT_EQ(error_of("m60a1", [](auto& in) { in["vehicle"]["spridlers"][0]["radius_in"] = 0.0; }),
              "/vehicle/spridlers/0/radius_in: value 0 out of range (expected a number > 0)");
}

TEST(ObstacleInput, BogieLimitsReversed) {
    EXPECT_EQ(error_of("m60a1", [](auto& in) { in["vehicle"]["supports"][0]["bogie"]["limit_down_deg"] = 30.0; }),
              "/vehicle/supports/0/bogie/limit_down_deg: bogie limits reversed: limit_down_deg 30 must be below limit_up_deg 28");
}

TEST(ObstacleInput, EmptyBottomProfile) {
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["bottom_profile"] = nlohmann::json::array(); }),
              "/vehicle/bottom_profile: empty bottom profile (expected at least 1 point {x_in, z_in}, front to rear)");
}

TEST(ObstacleInput, TrailerFieldsForAOneUnitVehicle) {
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["trailer"] = {{"tongue_weight_lb", 100.0}}; }),
              "/vehicle/trailer: trailer data given for a one-unit vehicle (expected no trailer when unit_count = 1)");
}

TEST(ObstacleInput, BottomProfilePointOnTheWrongSideOfTheHitch) {
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["bottom_profile"][5]["x_in"] = -1.0; }),
              "/vehicle/bottom_profile/5/x_in: bottom-profile point behind the hitch (expected x_in >= 0)");
}

TEST(ObstacleInput, MoreMistakesNamedByField) {
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["bottom_profile"][3]["x_in"] = 90.0; }),
              "/vehicle/bottom_profile/3/x_in: bottom profile not ordered front to rear (expected x_in < 88)");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["supports"][0]["raduis_in"] = 14.0; }),
              "/vehicle/supports/0/raduis_in: unknown field \"raduis_in\" (did you mean \"radius_in\"?)");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["obstacle"].erase("height_in"); }),
              "/obstacle/height_in: missing required field (expected a number >= 0)");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["obstacle"]["approach_angle_deg"] = 360.0; }),
              "/obstacle/approach_angle_deg: value 360 out of range (expected a number in (0, 360))");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["supports"].erase(1); }),
              "/vehicle/supports: expected exactly 2 supports (front, rear) for the prime mover, got 1");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["units"]["length"] = "mm"; }),
              "/vehicle/units/length: unknown value \"mm\" (expected one of \"in\")");
    EXPECT_EQ(error_of("m60a1", [](auto& in) { in["vehicle"].erase("spridlers"); }),
              "/vehicle/spridlers: missing required field (expected an array)");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["terrain"] = {{"rolling_resistance", {{"front", 1.5}}}}; }),
              "/terrain/rolling_resistance/front: value 1.5 out of range (expected a number in [0, 1])");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["unit_count"] = 2; }),
              "/vehicle/trailer: missing required field (expected an object)");
    EXPECT_EQ(error_of("m151", [](auto& in) { in["vehicle"]["supports"][0]["powered"] = {true, true}; }),
              "/vehicle/supports/0/powered: expected a boolean or an array of 1 boolean, got an array");
}

// The model reads its input through its declarations: every field it reads is declared (a read of
// an undeclared one throws std::logic_error), and every declared field is read by some input here
// except the ones listed, which the model accepts and ignores.
TEST(ObstacleInput, ReadsEveryDeclaredFieldThroughItsDeclaration) {
    const sweep::InputDeclarations decls(sweep::models::obstacle::declared_parameters(), true);
    nlohmann::json wheeled = obstacle_test::run_input(obstacle_test::vehicle_json("m151"), 3.15, 142.0, 5.88);
    nlohmann::json& v = wheeled["vehicle"];
    v["unit_count"] = 2;
    v["units"] = nlohmann::json::object();
    v["payload"] = {{"weight_lb", 100.0}, {"x_in", 50.0}, {"z_in", 30.0}};
    v["trailer"] = {{"tongue_weight_lb", 100.0},
                    {"cg_height_in", 20.0},
                    {"payload", {{"weight_lb", 10.0}, {"x_in", -20.0}, {"z_in", 10.0}}},
                    {"support",
                     {{"name", "trailer bogie"},
                      {"x_in", -60.0},
                      {"radius_in", 14.0},
                      {"load_lb", 500.0},
                      {"bogie", {{"width_in", 20.0}, {"limit_up_deg", 10.0}, {"limit_down_deg", -10.0}}}}},
                    {"bottom_profile", {{{"x_in", -10.0}, {"z_in", 12.0}}, {{"x_in", -100.0}, {"z_in", 12.0}}}}};
    sweep::models::obstacle::parse_input(decls.view(wheeled));
    sweep::models::obstacle::parse_input(decls.view(obstacle_test::run_input(obstacle_test::vehicle_json("m60a1"), 3.15, 142.0, 5.88)));
    EXPECT_EQ(decls.unread(), (std::vector<std::string>{"vehicle.label", "vehicle.source", "vehicle.notes", "terrain.description"}));
}
