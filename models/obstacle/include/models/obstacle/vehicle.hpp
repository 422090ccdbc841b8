// OBS78B vehicle: the input as read (VehicleInput) and the preprocessed vehicle (Vehicle) that the
// physics uses.
//
// Frames (NRMM Vol. II, Sec. II.B):
//   input coordinates   origin on the ground under the hitch, vehicle at rest on flat hard ground,
//                       x forward (direction of motion), z up. All VehicleInput lengths are in these.
//   vehicle coordinates origin at the hitch, x forward, z up: input z minus hitch_height_in (REFHT1).
// The preprocessor (listing lines L1902-2071) turns VehicleInput into polar vectors about the
// prime-mover CG (supports, spridlers, hitch) and about the hitch (trailer CG, trailer support,
// bottom-profile points). Angles are CCW-positive from +x, in radians inside; input angles in degrees.
//
// Support indices (0-based here; the listing's I = index + 1):
//   0 front support, 1 rear support, 2 trailer support, 3 front spridler, 4 rear spridler.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sweep::models::obstacle {

inline constexpr int support_slots = 5;
inline constexpr int front = 0, rear = 1, trailer_axle = 2, front_spridler = 3, rear_spridler = 4;

struct ProfilePoint {
    double x_in = 0.0;  // XCLC: forward of the hitch (input coordinates)
    double z_in = 0.0;  // YCLC: above the ground (input coordinates)
};

struct BogieInput {
    double width_in = 0.0;        // BWIDTH: wheel spacing b
    double limit_up_deg = 0.0;    // BALMU: CCW (front wheel up) limit, relative to the unit x-axis
    double limit_down_deg = 0.0;  // BALMD: CW limit (negative: front wheel below rear)
};

struct SupportInput {
    std::string name;
    double x_in = 0.0;       // ELL: support point forward of the hitch
    double radius_in = 0.0;  // EFFRAD: loaded wheel radius (incl. track thickness when tracked)
    double load_lb = 0.0;    // EQUILF: empty static load on the support (bogie: both wheels)
    std::optional<BogieInput> bogie;  // SFLAG = 1 when present
    std::array<bool, 2> powered{};    // IP(I,J), J = front/rear wheel of a bogie (single: [0])
    std::array<bool, 2> braked{};     // IB(I,J)
};

struct SpridlerInput {  // sprocket/idler of a tracked vehicle (supports 4 and 5)
    std::string name;
    double x_in = 0.0;       // ELL(4|5)
    double z_in = 0.0;       // ZS(4|5): centre height above ground
    double radius_in = 0.0;  // EFFRAD(4|5)
    bool powered = false;    // IP(4|5,1): read, not used by the listing
    bool braked = false;     // IB(4|5,1): read, not used by the listing
};

struct Payload {
    double weight_lb = 0.0;  // DELTW
    double x_in = 0.0;       // DEE: forward of the hitch
    double z_in = 0.0;       // ZEE: above the ground
};

struct TrailerInput {
    double tongue_weight_lb = 0.0;  // HTCHF2: vertical hitch force at rest
    double cg_height_in = 0.0;      // CGZ2: empty trailer CG above ground
    Payload payload;                // DELTW2, DEE2, ZEE2
    SupportInput support;           // support 3 (x_in negative: behind the hitch)
    std::vector<ProfilePoint> bottom_profile;  // XCLC2/YCLC2, front to rear, behind the hitch
};

struct VehicleInput {
    std::string title;
    bool tracked = false;     // NVEH1 = 0
    bool girderized = false;  // NFL = 0 (rigid track); flexible otherwise
    double hitch_height_in = 0.0;  // REFHT1
    double cg_height_in = 0.0;     // CGZ1: empty prime-mover CG above ground
    Payload payload;               // DELTW1, DEE1, ZEE1
    std::array<SupportInput, 2> supports;  // front, rear
    std::vector<ProfilePoint> bottom_profile;   // XCLC1/YCLC1, front to rear, at or ahead of the hitch
    std::array<SpridlerInput, 2> spridlers;     // tracked only
    std::optional<TrailerInput> trailer;        // NUNITS = 2
};

struct Polar {
    double r = 0.0;      // radius
    double angle = 0.0;  // rad, CCW from the unit x-axis
};

// The preprocessed vehicle (listing variable names in comments). Arrays have support_slots entries.
struct Vehicle {
    std::string title;
    int unit_count = 1;     // NUNITS
    int support_count = 2;  // NSUSP (spridlers not counted)
    bool tracked = false;   // NVEH1 = 0
    double hitch_height_in = 0.0;   // REFHT1
    double tongue_weight_lb = 0.0;  // HTCHF2

    std::array<bool, support_slots> bogie{};            // SFLAG
    std::array<std::array<bool, 2>, support_slots> powered{}, braked{};  // IP, IB
    std::array<double, support_slots> radius_in{};      // EFFRAD: real (rolling) radius
    std::array<double, support_slots> hub_radius_in{};  // EFTRAD: radius of the hub profile
    std::array<double, support_slots> x_in{};           // ELL
    std::array<double, support_slots> bogie_width_in{}; // BWIDTH
    std::array<double, support_slots> limit_up_rad{};   // BALMU
    std::array<double, support_slots> limit_down_rad{}; // BALMD
    std::array<double, 3> load_lb{};                    // EQUILF(1..3)
    double payload1_lb = 0.0, payload2_lb = 0.0;        // DELTW1, DELTW2

    // CG of each unit, wrt the hitch in unit axes (CGX, CGZ after the preprocessor) and its weight
    // force CGFZ (negative: downward).
    std::array<double, 2> cg_x_in{}, cg_z_in{}, cg_force_z_lb{};
    Polar cg_to_hitch;      // RHTCH(1), THETOH(1): prime-mover CG -> hitch
    Polar hitch_to_cg2;     // RHTCH(2), THETOH(2): hitch -> trailer CG
    std::array<Polar, support_slots> to_support{};  // RBC, THETAB: CG1 -> support (trailer: hitch ->)
    std::array<std::array<Polar, 2>, support_slots> to_limit_wheel{};  // RWLIM, TWLIM
    std::array<double, support_slots> spridler_z_in{};  // ZS(4..5), wrt hitch

    // Bottom profiles in polar form about the hitch (CRW, CAW), lowered by BPRFDL when tracked.
    std::vector<Polar> bottom1, bottom2;
    double profile_lowering_in = 0.0;  // BPRFDL
};

struct PreprocessOptions {
    bool profile_angle_snap = true;  // U4: |CAW| <= 0.01 rad -> 0 (listing); false: exact
};

Vehicle preprocess(const VehicleInput& input, const PreprocessOptions& options = {});

}  // namespace sweep::models::obstacle
