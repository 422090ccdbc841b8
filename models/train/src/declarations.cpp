// What the train model declares to the engine: every input path, every scalar output and series.
#include "models/train/declarations.hpp"

#include <string>

#include "models/train/car_fields.hpp"
#include "models/train/input.hpp"
#include "sweep/output_builder.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::models::train {

const std::vector<ParameterDecl>& declared_parameters() {
    static const std::vector<ParameterDecl> decls = [] {
        using namespace sweep::declare;
        std::vector<ParameterDecl> d;
        d.push_back(object("car_types").by_default(json::object())
                        .doc("car type definitions by name (configs/cars/train-*.json); each holds the consist[] car "
                             "fields below"));
        d.push_back(array("consist")
                        .doc("the cars, car 1 (rightmost, leading the impact) first: each a car type name or an object "
                             "{\"type\": name, field overrides...}; at least 2 cars (NC)"));
        d.push_back(any("consist[]").doc("one car: a car type name, or an object with an optional \"type\" and per-car fields"));
        d.push_back(string("consist[].type").by_default("")
                        .doc("car type name (a key of car_types); empty or absent: the object gives every field itself"));
        for (const auto& f : car_fields()) {
            d.push_back(number("consist[]." + std::string(f.key), std::string(f.unit))
                            .by_default(f.fallback ? json(*f.fallback) : json(nullptr))
                            .within(f.range)
                            .doc(std::string(f.fortran) + ": " + std::string(f.description) +
                                 (f.fallback ? "" : "; absent: the car type's value (required of a car without a type)")));
        }
        d.push_back(number("impact_speed_mph", "mph").at_least(0)
                        .usually(0, 15, "the report validates impacts up to 10 mph and its example runs at 12 mph; a speed "
                                        "in km/h is 1.6 times the mph value")
                        .doc("SPEED: speed of cars 1..impacted_car-1 toward the standing cars"));
        d.push_back(integer("impacted_car").at_least(2).doc("IM: number of the first impacted (standing) car, 2..NC"));
        d.push_back(object("options").by_default(json::object()).doc("model options (IJK, IT, IC)"));
        d.push_back(string("options.degrees_of_freedom").by_default("lading").one_of(dof_choices())
                        .doc("IJK: body (1, 6 states per car), lading (2, +lading), trucks (3, +front/rear truck "
                             "longitudinal), lading_and_trucks (4)"));
        d.push_back(string("options.truck_friction").by_default("coulomb").one_of(truck_friction_choices())
                        .doc("IT: friction in the truck vertical force, coulomb (1: truck_friction_force_kips) or "
                             "viscous (2: truck_damping_kip_s_per_in)"));
        d.push_back(boolean("options.impacted_end_coupled").by_default(false)
                        .doc("IC: true if the couplers at the impacted end engage (carry tension) after impact"));
        d.push_back(object("integration").by_default(json::object()).doc("RKGS controls (PRMT, ST1)"));
        d.push_back(number("integration.t_start_s", "s").by_default(0.0).doc("PRMT(1): initial time"));
        d.push_back(number("integration.t_end_s", "s").by_default(0.8).doc("PRMT(2): final time (> t_start_s)"));
        d.push_back(number("integration.step_s", "s").by_default(0.002).above(0)
                        .usually(1e-5, 0.01, "the report integrates with PRMT(3) = 0.002 s; a much larger increment "
                                             "steps over the draft gear's travel")
                        .doc("PRMT(3): initial increment; RKGS takes double steps of twice this"));
        d.push_back(number("integration.accuracy", "1").by_default(0.1).above(0)
                        .usually(1e-6, 1, "the report's example uses PRMT(4) = 0.1; a bound above 1 lets every step pass "
                                          "RKGS's error test")
                        .doc("PRMT(4): upper error bound of the step-doubling test"));
        d.push_back(number("integration.print_step_s", "s").by_default(0.004).above(0)
                        .doc("ST1: print interval (>= 2 step_s); also when XCO and SPO advance, so results "
                             "depend on it as in the original"));
        return d;
    }();
    return decls;
}

namespace {

Outputs build_outputs() {
    OutputBuilder b;
    Outputs o;
    o.impacted_buff_force =
        b.add({"impacted_coupler_peak_buff_force_kips", "kips", "most negative (compressive) force at the impacted coupler (cars IM-1, IM)",
               false, "peak_buff_force_kips"});
    o.impacted_buff_time =
        b.add({"impacted_coupler_peak_buff_time_s", "s", "time of impacted_coupler_peak_buff_force_kips (NaN: never in compression)", false,
               "", "never in compression"});
    o.impacted_draft_force = b.add({"impacted_coupler_peak_draft_force_kips", "kips",
                                    "most positive (tensile) force at the impacted coupler (0 when never in tension)"});
    o.impacted_draft_time = b.add(
        {"impacted_coupler_peak_draft_time_s", "s", "time of the peak draft force (NaN: never in tension)", false, "", "never in tension"});
    o.coupler_buff_force =
        b.add({"coupler_{i}_peak_buff_force_kips", "kips", "most negative force P(i+1) of coupler i (cars i, i+1)", true, ""});
    o.coupler_buff_time = b.add(
        {"coupler_{i}_peak_buff_time_s", "s", "time of the peak buff force (NaN: never in compression)", true, "", "never in compression"});
    o.coupler_draft_force = b.add({"coupler_{i}_peak_draft_force_kips", "kips", "most positive force of coupler i", true, ""});
    o.coupler_draft_time =
        b.add({"coupler_{i}_peak_draft_time_s", "s", "time of the peak draft force (NaN: never in tension)", true, "", "never in tension"});
    o.coupler_disengaged =
        b.add_integer({"coupler_{i}_disengaged", "1", "ICD(i): 1 if the coupler offset exceeded the coupler height (override)", true, ""});
    o.coupler_disengagement_time =
        b.add({"coupler_{i}_disengagement_time_s", "s", "time ICD(i) was raised (NaN: never)", true, "", "never disengaged"});
    o.car_peak_front_truck = b.add({"car_{i}_peak_front_truck_force_kips", "kips", "largest front truck vertical force FT(i)", true, ""});
    o.car_peak_rear_truck = b.add({"car_{i}_peak_rear_truck_force_kips", "kips", "largest rear truck vertical force RT(i)", true, ""});
    o.car_front_liftoff_time =
        b.add({"car_{i}_front_truck_liftoff_time_s", "s", "first accepted time the body left the front truck spring (FT = 0; NaN: never)",
               true, "", "never lifted off"});
    o.car_rear_liftoff_time =
        b.add({"car_{i}_rear_truck_liftoff_time_s", "s", "same for the rear truck (NaN: never)", true, "", "never lifted off"});
    o.car_front_separation_time =
        b.add({"car_{i}_front_truck_separation_time_s", "s", "time IFT(i) was raised: lift past the bolster pin length (NaN: never)", true,
               "", "never separated"});
    o.car_rear_separation_time =
        b.add({"car_{i}_rear_truck_separation_time_s", "s", "time IRT(i) was raised (NaN: never)", true, "", "never separated"});
    o.car_max_lading_displacement = b.add({"car_{i}_max_lading_displacement_in", "in",
                                           "largest |xL - x| of the lading relative to its car (lading options; NaN otherwise)", true, "",
                                           "no lading degree of freedom"});
    o.car_final_velocity =
        b.add({"car_{i}_final_velocity_in_per_s", "in/s", "body velocity dx/dt at t_end_s (negative = toward -x)", true, ""});
    o.derivative_calls = b.add_integer({"derivative_calls", "1", "FCT calls made by RKGS"});
    o.step_halvings = b.add_integer({"step_halvings", "1", "halvings forced by the RKGS error test (beyond the one per step doubling)"});
    o.max_ihlf = b.add_integer({"max_ihlf", "1", "largest IHLF (bisections of the initial increment) reached"});
    o.accepted_steps = b.add_integer({"accepted_steps", "1", "accepted RKGS double steps"});
    o.decls = b.take();
    return o;
}

SeriesOutputs build_series() {
    SeriesBuilder b;
    SeriesOutputs s;
    s.print_time = b.add({"print_time_s", "s", "T of each print (every print_step_s, as OUTP)"});
    s.print_ihlf = b.add({"print_ihlf", "1", "IHLF at each print"});
    s.car_x = b.add({"car_x_in", "in", "x of every car at every print (print-major: NC values per print)"});
    s.car_velocity = b.add({"car_velocity_in_per_s", "in/s", "dx/dt of every car at every print"});
    s.car_y = b.add({"car_y_in", "in", "y of every car at every print"});
    s.car_vertical_velocity = b.add({"car_vertical_velocity_in_per_s", "in/s", "dy/dt of every car at every print"});
    s.car_pitch = b.add({"car_pitch_rad", "rad", "theta of every car at every print"});
    s.car_pitch_rate = b.add({"car_pitch_rate_rad_per_s", "rad/s", "dtheta/dt of every car at every print"});
    s.lading_x = b.add({"lading_x_in", "in", "xL of every car at every print (lading options)"});
    s.lading_velocity = b.add({"lading_velocity_in_per_s", "in/s", "dxL/dt of every car at every print (lading options)"});
    s.front_truck_x = b.add({"front_truck_x_in", "in", "xF of every car at every print (truck options)"});
    s.front_truck_velocity = b.add({"front_truck_velocity_in_per_s", "in/s", "dxF/dt (truck options)"});
    s.rear_truck_x = b.add({"rear_truck_x_in", "in", "xR (truck options)"});
    s.rear_truck_velocity = b.add({"rear_truck_velocity_in_per_s", "in/s", "dxR/dt (truck options)"});
    s.coupler_force = b.add({"coupler_force_kips", "kips", "P(I+1), I = 1..NC, at every print (the last is 0)"});
    s.coupler_x1 = b.add({"coupler_x1_in", "in", "X1(I), I = 1..NC"});
    s.coupler_x2 = b.add({"coupler_x2_in", "in", "X2(I), I = 1..NC"});
    s.coupler_xc = b.add({"coupler_xc_in", "in", "XC(I), I = 1..NC"});
    s.vertical_coupler_force = b.add({"vertical_coupler_force_kips", "kips", "V(I+1), I = 1..NC"});
    s.lading_force = b.add({"lading_force_kips", "kips", "FL(I)"});
    s.front_truck_horizontal_force = b.add({"front_truck_horizontal_force_kips", "kips", "FH(I)"});
    s.rear_truck_horizontal_force = b.add({"rear_truck_horizontal_force_kips", "kips", "RH(I)"});
    s.front_truck_vertical_force = b.add({"front_truck_vertical_force_kips", "kips", "FT(I)"});
    s.rear_truck_vertical_force = b.add({"rear_truck_vertical_force_kips", "kips", "RT(I)"});
    s.front_center_plate_displacement = b.add({"front_center_plate_displacement_in", "in", "FD(I)"});
    s.rear_center_plate_displacement = b.add({"rear_center_plate_displacement_in", "in", "RD(I)"});
    s.coupler_offset = b.add({"coupler_offset_in", "in", "SP(I)"});
    s.front_truck_separated = b.add({"front_truck_separated", "1", "IFT(I)"});
    s.rear_truck_separated = b.add({"rear_truck_separated", "1", "IRT(I)"});
    s.coupler_disengaged_flag = b.add({"coupler_disengaged", "1", "ICD(I)"});
    s.decls = b.take();
    return s;
}

}  // namespace

const Outputs& declared_outputs() { return built_once<build_outputs>(); }
const SeriesOutputs& declared_series() { return built_once<build_series>(); }

}  // namespace sweep::models::train
