#include "models/train/car_fields.hpp"

namespace sweep::models::train {
namespace {

Range positive() {
    Range r;
    r.min = 0.0;
    r.min_exclusive = true;
    return r;
}
Range non_negative() {
    Range r;
    r.min = 0.0;
    return r;
}
Range any_finite() { return Range{}; }

}  // namespace

const std::vector<CarField>& car_fields() {
    static const std::vector<CarField> fields = {
        {"weight_kips", "W", "kips", &Car::weight_kips, positive(), std::nullopt,
         "car body weight (without lading and trucks); the body equation divides by it"},
        {"lading_weight_kips", "WL", "kips", &Car::lading_weight_kips, non_negative(), 0.0,
         "lading weight (0: no lading; with the body-only options add it to the body weight yourself "
         "for the longitudinal mass, as the report says)"},
        {"truck_weight_kips", "WT", "kips", &Car::truck_weight_kips, non_negative(), std::nullopt,
         "weight of each truck (> 0 required with truck degrees of freedom)"},
        {"half_coupler_span_in", "C", "in", &Car::half_coupler_span_in, non_negative(), std::nullopt,
         "half length between coupler faces"},
        {"half_truck_centers_in", "B", "in", &Car::half_truck_centers_in, non_negative(), std::nullopt,
         "half distance between truck centres (centre plates)"},
        {"cg_above_center_plate_in", "H", "in", &Car::cg_above_center_plate_in, any_finite(), std::nullopt,
         "height of the body C.G. above the centre plate"},
        {"cg_above_coupler_in", "E", "in", &Car::cg_above_coupler_in, any_finite(), std::nullopt,
         "height of the body C.G. above the coupler"},
        {"pitch_inertia_kip_in_s2", "RMI", "kip*in*s^2", &Car::pitch_inertia_kip_in_s2, positive(),
         std::nullopt, "body mass moment of inertia in pitch"},
        {"underframe_stiffness_kips_per_in", "UK", "kips/in", &Car::underframe_stiffness_kips_per_in,
         positive(), std::nullopt, "underframe spring rate (ES3)"},
        {"draft_gear_stiffness_kips_per_in", "DK", "kips/in", &Car::draft_gear_stiffness_kips_per_in,
         positive(), std::nullopt, "draft gear loading spring rate"},
        {"draft_gear_hysteresis_load_kips", "HL", "kips", &Car::draft_gear_hysteresis_load_kips,
         positive(), std::nullopt, "draft gear hysteresis load (unloading rate HL/DST)"},
        {"draft_gear_travel_in", "DST", "in", &Car::draft_gear_travel_in, positive(), std::nullopt,
         "draft gear spring travel"},
        {"coupler_slack_in", "HCS", "in", &Car::coupler_slack_in, non_negative(), 0.0,
         "horizontal coupler slack of this car's coupler (a coupler's slack is the sum of both cars')"},
        {"truck_vertical_stiffness_kips_per_in", "TVK", "kips/in", &Car::truck_vertical_stiffness_kips_per_in,
         positive(), std::nullopt, "truck vertical spring rate (per truck)"},
        {"bolster_stiffness_kips_per_in", "BK", "kips/in", &Car::bolster_stiffness_kips_per_in,
         non_negative(), std::nullopt, "bolster spring rate once the truck spring has bottomed"},
        {"truck_spring_travel_in", "TST", "in", &Car::truck_spring_travel_in, non_negative(), std::nullopt,
         "truck spring travel before bottoming"},
        {"truck_friction_force_kips", "TF", "kips", &Car::truck_friction, non_negative(), 0.0,
         "truck vertical Coulomb friction force (read when options.truck_friction is \"coulomb\")"},
        {"truck_damping_kip_s_per_in", "TF", "kip*s/in", &Car::truck_friction, non_negative(), 0.0,
         "truck vertical viscous friction rate (read when options.truck_friction is \"viscous\")"},
        {"coupler_vertical_stiffness_kips_per_in", "CVK", "kips/in",
         &Car::coupler_vertical_stiffness_kips_per_in, positive(), std::nullopt,
         "coupler shank vertical spring rate"},
        {"coupler_vertical_friction_coeff", "CVF", "1", &Car::coupler_vertical_friction_coeff,
         non_negative(), std::nullopt, "friction coefficient along the coupler faces"},
        {"vertical_coupler_slack_in", "VCS", "in", &Car::vertical_coupler_slack_in, non_negative(),
         std::nullopt, "vertical coupler slack"},
        {"lading_stiffness_kips_per_in", "RLK", "kips/in", &Car::lading_stiffness_kips_per_in,
         non_negative(), 0.0, "spring rate between lading and body (lading options)"},
        {"lading_friction_coeff", "RLF", "1", &Car::lading_friction_coeff, non_negative(), 0.0,
         "friction coefficient between lading and body (lading options)"},
        {"truck_horizontal_stiffness_kips_per_in", "THK", "kips/in",
         &Car::truck_horizontal_stiffness_kips_per_in, non_negative(), 0.0,
         "spring rate between truck and body (truck options)"},
        {"truck_horizontal_friction_coeff", "THF", "1", &Car::truck_horizontal_friction_coeff,
         non_negative(), 0.0, "friction coefficient between truck and body (truck options)"},
    };
    return fields;
}

const CarField& truck_friction_field(TruckFriction friction) {
    const auto& fields = car_fields();
    const std::string_view key =
        friction == TruckFriction::coulomb ? "truck_friction_force_kips" : "truck_damping_kip_s_per_in";
    for (const auto& f : fields) {
        if (f.key == key) return f;
    }
    return fields.front();  // unreachable: both keys are in the table
}

}  // namespace sweep::models::train
