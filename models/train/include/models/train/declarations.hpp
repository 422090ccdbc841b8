// What the train model declares to the engine: every input path, every scalar output and series.
#pragma once

#include <cstdint>
#include <vector>

#include "sweep/model.hpp"

namespace sweep::models::train {

const std::vector<ParameterDecl>& declared_parameters();

// The indices RunResult::set and SeriesValue take, handed back by the builders that declare them.
struct Outputs {
    std::vector<OutputDecl> decls;
    std::uint32_t impacted_buff_force,
        impacted_buff_time,
        impacted_draft_force,
        impacted_draft_time,
        coupler_buff_force,
        coupler_buff_time,
        coupler_draft_force,
        coupler_draft_time,
        coupler_disengaged,
        coupler_disengagement_time,
        car_peak_front_truck,
        car_peak_rear_truck,
        car_front_liftoff_time,
        car_rear_liftoff_time,
        car_front_separation_time,
        car_rear_separation_time,
        car_max_lading_displacement,
        car_final_velocity,
        derivative_calls,
        step_halvings,
        max_ihlf,
        accepted_steps;
};
const Outputs& declared_outputs();

struct SeriesOutputs {
    std::vector<SeriesDecl> decls;
    std::uint32_t print_time,
        print_ihlf,
        car_x,
        car_velocity,
        car_y,
        car_vertical_velocity,
        car_pitch,
        car_pitch_rate,
        lading_x,
        lading_velocity,
        front_truck_x,
        front_truck_velocity,
        rear_truck_x,
        rear_truck_velocity,
        coupler_force,
        coupler_x1,
        coupler_x2,
        coupler_xc,
        vertical_coupler_force,
        lading_force,
        front_truck_horizontal_force,
        rear_truck_horizontal_force,
        front_truck_vertical_force,
        rear_truck_vertical_force,
        front_center_plate_displacement,
        rear_center_plate_displacement,
        coupler_offset,
        front_truck_separated,
        rear_truck_separated,
        coupler_disengaged_flag;
};
const SeriesOutputs& declared_series();

}  // namespace sweep::models::train
