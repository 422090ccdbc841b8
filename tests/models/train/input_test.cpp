// The JSON input: defaults, overrides, and bad car data rejected before the run with the car and
// field named (messages asserted verbatim).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "models/train/declarations.hpp"
#include "models/train/input.hpp"
#include "models/train/plugin.hpp"
#include "sweep/error.hpp"
#include "sweep/input_declarations.hpp"

namespace {

using nlohmann::json;
using namespace sweep::models::train;

json car(double weight, double lading) {
    return json{{"weight_kips", weight},
                {"lading_weight_kips", lading},
                {"truck_weight_kips", 10.0},
                {"half_coupler_span_in", 440.0},
                {"half_truck_centers_in", 354.0},
                {"cg_above_center_plate_in", 50.0},
                {"cg_above_coupler_in", 40.0},
                {"pitch_inertia_kip_in_s2", 31000.0},
                {"underframe_stiffness_kips_per_in", 800.0},
                {"draft_gear_stiffness_kips_per_in", 86.4},
                {"draft_gear_hysteresis_load_kips", 40.0},
                {"draft_gear_travel_in", 2.5},
                {"truck_vertical_stiffness_kips_per_in", 90.0},
                {"bolster_stiffness_kips_per_in", 1500.0},
                {"truck_spring_travel_in", 2.5},
                {"coupler_vertical_stiffness_kips_per_in", 75.0},
                {"coupler_vertical_friction_coeff", 0.2},
                {"vertical_coupler_slack_in", 1.2}};
}

json input() {
    return json{{"car_types", {{"tank", car(85.5, 132.9)}, {"box", car(29.0, 0.0)}}},
                {"consist", {"tank", "tank", "box"}},
                {"impact_speed_mph", 12.0},
                {"impacted_car", 3}};
}

void expect_error(const json& in, const std::string& pointer, const std::string& message) {
    try {
        parse_problem(in);
        ADD_FAILURE() << "accepted; expected " << pointer << ": " << message;
    } catch (const sweep::InputError& e) {
        EXPECT_EQ(e.pointer(), pointer);
        EXPECT_EQ(e.message(), message);
    }
}

TEST(TrainInput, DefaultsAndTypes) {
    const Problem p = parse_problem(input());
    ASSERT_EQ(p.cars.size(), 3u);
    EXPECT_EQ(p.cars[2].type, "box");
    EXPECT_EQ(p.cars[2].weight_kips, 29.0);
    EXPECT_EQ(p.cars[0].coupler_slack_in, 0.0);  // default
    EXPECT_EQ(p.dof, DegreesOfFreedom::lading);
    EXPECT_EQ(p.truck_friction, TruckFriction::coulomb);
    EXPECT_FALSE(p.impacted_end_coupled);
    EXPECT_EQ(p.impacted_car, 3);
    EXPECT_EQ(p.integration.t_end_s, 0.8);
    EXPECT_EQ(p.integration.step_s, 0.002);
    EXPECT_EQ(p.integration.print_step_s, 0.004);
}

TEST(TrainInput, PerCarOverrideAndOptions) {
    json in = input();
    in["consist"][1] = {{"type", "tank"}, {"weight_kips", 90.0}, {"truck_damping_kip_s_per_in", 0.5}};
    in["options"] = {{"degrees_of_freedom", "lading_and_trucks"}, {"truck_friction", "viscous"},
                     {"impacted_end_coupled", true}};
    const Problem p = parse_problem(in);
    EXPECT_EQ(p.cars[1].weight_kips, 90.0);
    EXPECT_EQ(p.cars[0].weight_kips, 85.5);
    EXPECT_EQ(p.cars[1].truck_friction, 0.5);  // viscous reads truck_damping_kip_s_per_in
    EXPECT_EQ(p.dof, DegreesOfFreedom::lading_and_trucks);
    EXPECT_TRUE(p.impacted_end_coupled);
}

TEST(TrainInput, NegativeWeightNamesTheCarAndField) {
    json in = input();
    in["car_types"]["box"]["weight_kips"] = -29.0;
    expect_error(in, "/car_types/box/weight_kips", "car 3 (box): value -29 out of range (expected a number > 0)");
}

// A consist entry "" names no car type and gives no field: refused (it once read through a null
// car type).
TEST(TrainInput, AnEmptyCarTypeNameIsRefused) {
    json in = input();
    in["consist"][1] = "";
    expect_error(in, "/consist/1", "expected a car type name or a car object, got an empty string");
}

TEST(TrainInput, OverrideErrorPointsAtTheOverride) {
    json in = input();
    in["consist"][0] = {{"type", "tank"}, {"lading_weight_kips", -1.0}};
    expect_error(in, "/consist/0/lading_weight_kips",
                 "car 1 (tank): value -1 out of range (expected a number >= 0)");
}

TEST(TrainInput, ZeroStiffnessWhereItDivides) {
    json in = input();
    in["car_types"]["tank"]["underframe_stiffness_kips_per_in"] = 0.0;
    expect_error(in, "/car_types/tank/underframe_stiffness_kips_per_in",
                 "car 1 (tank): value 0 out of range (expected a number > 0)");
    in = input();
    in["car_types"]["box"]["coupler_vertical_stiffness_kips_per_in"] = 0.0;
    expect_error(in, "/car_types/box/coupler_vertical_stiffness_kips_per_in",
                 "car 3 (box): value 0 out of range (expected a number > 0)");
    in = input();
    in["car_types"]["box"]["truck_vertical_stiffness_kips_per_in"] = 0.0;
    expect_error(in, "/car_types/box/truck_vertical_stiffness_kips_per_in",
                 "car 3 (box): value 0 out of range (expected a number > 0)");
}

TEST(TrainInput, DraftGearTravelZero) {
    json in = input();
    in["car_types"]["tank"]["draft_gear_travel_in"] = 0.0;
    expect_error(in, "/car_types/tank/draft_gear_travel_in", "car 1 (tank): value 0 out of range (expected a number > 0)");
}

TEST(TrainInput, AtLeastTwoCars) {
    json in = input();
    in["consist"] = {"tank"};
    in["impacted_car"] = 2;
    expect_error(in, "/consist", "expected an array of at least 2 elements, got 1");
}

TEST(TrainInput, ImpactedCarOutOfRange) {
    json in = input();
    in["impacted_car"] = 4;
    expect_error(in, "/impacted_car",
                 "value 4 out of range for \"impacted_car\" (expected an integer in [2, N], N = 3 cars in the consist)");
    in["impacted_car"] = 1;
    expect_error(in, "/impacted_car",
                 "value 1 out of range for \"impacted_car\" (expected an integer in [2, N], N = 3 cars in the consist)");
    in.erase("impacted_car");
    expect_error(in, "/impacted_car",
                 "missing required field (expected an integer in [2, N], N = 3 cars in the consist)");
}

TEST(TrainInput, MissingRequiredFieldNamesTheCar) {
    json in = input();
    in["car_types"]["box"].erase("pitch_inertia_kip_in_s2");
    expect_error(in, "/car_types/box/pitch_inertia_kip_in_s2",
                 "car 3 (box): missing required field \"pitch_inertia_kip_in_s2\" (expected a number > 0, "
                 "kip*in*s^2)");
}

TEST(TrainInput, TruckOptionsNeedTruckWeight) {
    json in = input();
    in["car_types"]["box"]["truck_weight_kips"] = 0.0;
    in["options"] = {{"degrees_of_freedom", "trucks"}};
    expect_error(in, "/consist/2",
                 "car 3 (box): truck_weight_kips must be > 0 with degrees_of_freedom \"trucks\" (the truck "
                 "equation divides by it)");
}

TEST(TrainInput, UnknownCarTypeAndTypos) {
    json in = input();
    in["consist"][2] = "bx";
    expect_error(in, "/consist/2", "unknown car type \"bx\" (did you mean \"box\"?)");
    in = input();
    in["car_types"]["box"]["weight_kip"] = 1.0;
    expect_error(in, "/car_types/box/weight_kip", "unknown field \"weight_kip\" (did you mean \"weight_kips\"?)");
    in = input();
    in["impact_speed"] = 1.0;
    expect_error(in, "/impact_speed", "unknown field \"impact_speed\" (did you mean \"impact_speed_mph\"?)");
}

TEST(TrainInput, IntegrationControls) {
    json in = input();
    in["integration"] = {{"t_end_s", 0.0}};
    expect_error(in, "/integration/t_end_s",
                 "value 0 out of range for \"integration.t_end_s\" (expected a number > integration.t_start_s = 0 s)");
    in["integration"] = {{"t_start_s", 0.5}, {"t_end_s", 0.25}};
    expect_error(in, "/integration/t_end_s",
                 "value 0.25 out of range for \"integration.t_end_s\" (expected a number > integration.t_start_s = 0.5 s)");
    in["integration"] = {{"step_s", 0.0}};
    expect_error(in, "/integration/step_s", "value 0 out of range (expected a number > 0)");
}

TEST(TrainInput, CheckRejectsBeforeRunning) {
    const auto model = sweep::models::make_train_model();
    json in = input();
    in["car_types"]["box"]["weight_kips"] = -29.0;
    EXPECT_THROW(model->check(in), sweep::InputError);
    EXPECT_NO_THROW(model->check(input()));
}

TEST(TrainInput, EveryInputPathIsDeclared) {
    const auto model = sweep::models::make_train_model();
    std::vector<std::string> paths;
    for (const auto& d : model->parameters()) paths.push_back(d.path);
    for (const char* p : {"impact_speed_mph", "impacted_car", "options.degrees_of_freedom", "options.truck_friction",
                          "options.impacted_end_coupled", "integration.t_end_s", "integration.step_s",
                          "integration.accuracy", "integration.print_step_s", "consist[].weight_kips",
                          "consist[].truck_horizontal_friction_coeff", "consist[].type", "car_types"}) {
        EXPECT_NE(std::find(paths.begin(), paths.end(), p), paths.end()) << p;
    }
    for (const auto& o : model->outputs()) EXPECT_FALSE(o.unit.empty()) << o.name;
}

}  // namespace

// The model reads its input through its declarations: every field it reads is declared (a read of
// an undeclared one throws std::logic_error), and a consist with an override object under each
// truck-friction option reads every declared field.
TEST(TrainInput, ReadsEveryDeclaredFieldThroughItsDeclaration) {
    const sweep::InputDeclarations decls(declared_parameters(), true);
    json in = input();
    in["consist"][1] = {{"type", "tank"}, {"weight_kips", 90.0}};
    parse_problem(decls.view(in));
    in["options"] = {{"truck_friction", "viscous"}};
    parse_problem(decls.view(in));
    EXPECT_EQ(decls.unread(), std::vector<std::string>{});
}
