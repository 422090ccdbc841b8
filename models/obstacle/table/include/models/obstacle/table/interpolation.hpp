// NRMM's 3-D linear interpolation in the obstacle table (Areal Module; NRMM User's Guide Vol. II,
// Sec. I: "a three-dimensional linear interpolation routine which, for any given set of obstacle
// parameters, approximates from the derived table the corresponding vehicle clearance ... and
// associated traction requirements").
//
// Trilinear over the height x angle x width grid, in the table's own units: HOVALS in, AVALS rad
// (the printed, 2-decimal values), WVALS in. A query outside the grid is clamped to the grid edge
// on that axis, with a warning. Corners that get zero weight are not read, so a query at a grid
// node needs only that node.
#pragma once

#include <string>
#include <vector>

#include "models/obstacle/table/table_reader.hpp"

namespace sweep::models::obstacle::table {

struct ObstacleQuery {
    double height_in = 0.0;
    double approach_angle_deg = 0.0;  // OBAA in degrees; converted to radians to match AVALS
    double width_in = 0.0;
};

struct InterpolatedValues {
    double min_clearance_in = 0.0;  // CLRMIN
    double max_force_lb = 0.0;      // FOOMAX
    double mean_force_lb = 0.0;     // FOO
    std::vector<std::string> warnings;  // clamping, corners flagged by EQSOL
};

// Throws FileInputError(file, "line N", ...) when a corner it needs has no value in the table.
InterpolatedValues interpolate(const LegacyTable& table, const ObstacleQuery& query, const std::string& file);

}  // namespace sweep::models::obstacle::table
