#include "models/dymol/importer.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "models/common/fortran_cards.hpp"
#include "models/dymol/declarations.hpp"
#include "models/dymol/params.hpp"
#include "sweep/error.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::models::dymol {
namespace {

constexpr double max_crossing_records = 1e6;  // grade-crossing profile records a deck may ask for

using nlohmann::json;
namespace fortran = sweep::models::fortran;

std::string trim(const std::string& s) { return std::string(fortran::trimmed(s)); }

// The deck's cards, padded to 80 columns as a card is; blanks inside a field are ignored (BN).
class CardReader {
public:
    CardReader(const std::string& text, std::string file) : deck_(text, std::move(file)) {}

    bool at_end() const { return deck_.only_blanks_left(); }

    // Next card, padded to 80 columns.
    const std::string& card(const std::string& what) {
        if (deck_.exhausted()) deck_.fail_at(deck_.line() + 1, "unexpected end of deck (expected " + what + ")");
        current_ = deck_.next();
        if (current_.size() < 80) current_.resize(80, ' ');
        what_ = what;
        return current_;
    }
    std::size_t line() const { return deck_.line(); }

    std::string field(int first_col, int width) const { return std::string(fortran::field(current_, first_col, width)); }

    double real(int first_col, int width, int decimals, const char* name) const {
        const auto v = fortran::read_real(fortran::field(current_, first_col, width), decimals);
        if (!v) fail(name, first_col, width, "a real number");
        return *v;
    }
    long long integer(int first_col, int width, const char* name) const {
        const auto v = fortran::read_integer(fortran::field(current_, first_col, width));
        if (!v) fail(name, first_col, width, "an integer");
        return *v;
    }
    [[noreturn]] void fail(const char* name, int first_col, int width, const char* expected) const {
        deck_.fail(what_ + ", columns " + std::to_string(first_col) + "-" + std::to_string(first_col + width - 1) + " (" +
                   name + "): expected " + expected + ", got \"" + trim(field(first_col, width)) + "\"");
    }
    [[noreturn]] void fail(const std::string& message) const { deck_.fail(message); }
    // About a card read earlier (its line() then).
    [[noreturn]] void fail_at(std::size_t line, const std::string& message) const { deck_.fail_at(line, message); }

private:
    fortran::CardDeck deck_;
    std::string current_;
    std::string what_;
};

// Two values of an axle-pair card (8E10.3): (J=1,2).
std::pair<double, double> pair_card(CardReader& r, const std::string& what, const char* name) {
    r.card(what);
    return {r.real(1, 10, 3, name), r.real(11, 10, 3, name)};
}

json side(double load, double sk, double cs, double tk, double ct) {
    return {{"static_load_lb", load},
            {"suspension_stiffness_lb_per_in", sk},
            {"suspension_damping_lb_s_per_in", cs},
            {"tire_stiffness_lb_per_in", tk},
            {"tire_damping_lb_s_per_in", ct}};
}

json pavement(double pk, double cp, double wt) {
    return {{"stiffness_lb_per_in", pk}, {"damping_lb_s_per_in", cp}, {"vibrating_weight_lb", wt}};
}

std::string number_text(double v) {
    std::ostringstream out;
    out.precision(10);
    out << v;
    return out.str();
}

// A value read from the card at `line`, held to the range `sweep models dymol` declares for `path`.
void check_range(const CardReader& r, std::size_t line, const std::string& name, double value, const std::string& path) {
    if (auto why = declare::out_of_range(declare::declaration(declared_parameters(), path), value, name, path))
        r.fail_at(line, *why);
}

// Both values of the axle-pair card just read: NAME(1) is the front axle's, NAME(2) the rear's;
// `pattern` names the parameter with "{axle}" for front or rear.
void check_pair(const CardReader& r, const std::string& name, std::pair<double, double> values, const std::string& pattern) {
    const auto at = pattern.find("{axle}");
    check_range(r, r.line(), name + "(1)", values.first, pattern.substr(0, at) + "front" + pattern.substr(at + 6));
    check_range(r, r.line(), name + "(2)", values.second, pattern.substr(0, at) + "rear" + pattern.substr(at + 6));
}

// Cards 2-3: the grade crossing's geometry (NLCROS != 0); sets NREC from its total length.
json read_crossing(CardReader& r, double dspace, std::size_t card1_line, long long& nrec) {
    json crossing;
    r.card("card 2 (i)");
    const char* names1[] = {"A1", "A2", "B1", "B2", "C1", "C2", "D1", "D2"};
    double v1[8];
    for (int i = 0; i < 8; ++i) v1[i] = r.real(1 + 10 * i, 10, 2, names1[i]);
    const char* keys1[] = {"approach_length_in", "departure_length_in", "ramp_length_in", "exit_ramp_length_in",
                           "gap_width_in",       "exit_gap_width_in",   "flangeway_width_in", "exit_flangeway_width_in"};
    for (int i = 0; i < 8; ++i) check_range(r, r.line(), names1[i], v1[i], std::string("crossing.") + keys1[i]);
    r.card("card 2 (ii)");
    const double t1 = r.real(1, 10, 2, "T1"), t2 = r.real(11, 10, 2, "T2"), ee = r.real(21, 10, 2, "EE");
    check_range(r, r.line(), "T1", t1, "crossing.rail_top_width_in");
    check_range(r, r.line(), "T2", t2, "crossing.exit_rail_top_width_in");
    check_range(r, r.line(), "EE", ee, "crossing.middle_length_in");
    r.card("card 3");
    const char* names3[] = {"SM1", "SM2", "BH1", "BH2", "CH1", "CH2", "TH1", "TH2", "DH1", "DH2"};
    double v3[10];
    for (int i = 0; i < 10; ++i) v3[i] = r.real(1 + 5 * i, 5, 3, names3[i]);
    crossing = {{"approach_length_in", v1[0]},     {"departure_length_in", v1[1]},
                {"ramp_length_in", v1[2]},         {"exit_ramp_length_in", v1[3]},
                {"gap_width_in", v1[4]},           {"exit_gap_width_in", v1[5]},
                {"flangeway_width_in", v1[6]},     {"exit_flangeway_width_in", v1[7]},
                {"rail_top_width_in", t1},         {"exit_rail_top_width_in", t2},
                {"middle_length_in", ee},          {"ramp_toe_step_in", v3[0]},
                {"exit_ramp_toe_step_in", v3[1]},  {"ramp_rise_in", v3[2]},
                {"exit_ramp_rise_in", v3[3]},      {"gap_depth_in", v3[4]},
                {"exit_gap_depth_in", v3[5]},      {"rail_height_in", v3[6]},
                {"exit_rail_height_in", v3[7]},    {"flangeway_depth_in", v3[8]},
                {"exit_flangeway_depth_in", v3[9]}};
    // Main program: X = sum of all lengths; NREC = X/XDIST + 1 with XDIST = 750*DSPACE.
    const double x = v1[0] + v1[1] + v1[2] + v1[3] + t1 + t2 + v1[4] + v1[5] + v1[6] + v1[7] + ee;
    check_range(r, card1_line, "DSPACE", dspace, "profile.spacing_in");  // before it divides
    // A crossing of a million 750-point records (>= 11 000 miles at 1 in spacing) is a misread
    // card, and a larger count would not even convert to an integer (found by fuzzing).
    const double records = x / (dspace * static_cast<double>(units::points_per_record));
    if (!(records >= 0.0 && records < max_crossing_records)) {
        r.fail_at(card1_line, "cards 2-3: the crossing's lengths sum to " + number_text(x) + " in, " + number_text(records) +
                                  " profile records at DSPACE = " + number_text(dspace) + " in (expected fewer than " +
                                  number_text(max_crossing_records) + ")");
    }
    nrec = static_cast<long long>(records) + 1;
    return crossing;
}

// Cards 9-26, J = 1 front, 2 rear: each axle's vehicle data and the pavement under its wheels.
struct AxleCards {
    json front;
    json rear;
    json pavement;
};

AxleCards read_axle_cards(CardReader& r) {
    const auto [w1, w2] = pair_card(r, "card 9", "W(J)");
    check_pair(r, "W", {w1, w2}, "vehicle.{axle}.track_width_in");
    const auto [axawt1, axawt2] = pair_card(r, "card 10", "AXAWT(J)");
    check_pair(r, "AXAWT", {axawt1, axawt2}, "vehicle.{axle}.assembly_weight_lb");
    const auto [skr1, skr2] = pair_card(r, "card 11", "SKR(J)");
    check_pair(r, "SKR", {skr1, skr2}, "vehicle.{axle}.right.suspension_stiffness_lb_per_in");
    const auto [skl1, skl2] = pair_card(r, "card 12", "SKL(J)");
    check_pair(r, "SKL", {skl1, skl2}, "vehicle.{axle}.left.suspension_stiffness_lb_per_in");
    const auto [csr1, csr2] = pair_card(r, "card 13", "CSR(J)");
    check_pair(r, "CSR", {csr1, csr2}, "vehicle.{axle}.right.suspension_damping_lb_s_per_in");
    const auto [csl1, csl2] = pair_card(r, "card 14", "CSL(J)");
    check_pair(r, "CSL", {csl1, csl2}, "vehicle.{axle}.left.suspension_damping_lb_s_per_in");
    const auto [tkr1, tkr2] = pair_card(r, "card 15", "TKR(J)");
    check_pair(r, "TKR", {tkr1, tkr2}, "vehicle.{axle}.right.tire_stiffness_lb_per_in");
    const auto [tkl1, tkl2] = pair_card(r, "card 16", "TKL(J)");
    check_pair(r, "TKL", {tkl1, tkl2}, "vehicle.{axle}.left.tire_stiffness_lb_per_in");
    const auto [ctr1, ctr2] = pair_card(r, "card 17", "CTR(J)");
    check_pair(r, "CTR", {ctr1, ctr2}, "vehicle.{axle}.right.tire_damping_lb_s_per_in");
    const auto [ctl1, ctl2] = pair_card(r, "card 18", "CTL(J)");
    check_pair(r, "CTL", {ctl1, ctl2}, "vehicle.{axle}.left.tire_damping_lb_s_per_in");
    const auto [wr1, wr2] = pair_card(r, "card 19", "AXWTR(J)");
    check_pair(r, "AXWTR", {wr1, wr2}, "vehicle.{axle}.right.static_load_lb");
    const auto [wl1, wl2] = pair_card(r, "card 20", "AXWTL(J)");
    check_pair(r, "AXWTL", {wl1, wl2}, "vehicle.{axle}.left.static_load_lb");
    const auto [pkr1, pkr2] = pair_card(r, "card 21", "PKR(J)");
    check_pair(r, "PKR", {pkr1, pkr2}, "pavement.{axle}.right.stiffness_lb_per_in");
    const auto [pkl1, pkl2] = pair_card(r, "card 22", "PKL(J)");
    check_pair(r, "PKL", {pkl1, pkl2}, "pavement.{axle}.left.stiffness_lb_per_in");
    const auto [cpr1, cpr2] = pair_card(r, "card 23", "CPR(J)");
    check_pair(r, "CPR", {cpr1, cpr2}, "pavement.{axle}.right.damping_lb_s_per_in");
    const auto [cpl1, cpl2] = pair_card(r, "card 24", "CPL(J)");
    check_pair(r, "CPL", {cpl1, cpl2}, "pavement.{axle}.left.damping_lb_s_per_in");
    const auto [pvr1, pvr2] = pair_card(r, "card 25", "PVWTR(J)");
    check_pair(r, "PVWTR", {pvr1, pvr2}, "pavement.{axle}.right.vibrating_weight_lb");
    const auto [pvl1, pvl2] = pair_card(r, "card 26", "PVWTL(J)");
    check_pair(r, "PVWTL", {pvl1, pvl2}, "pavement.{axle}.left.vibrating_weight_lb");
    AxleCards axles;
    axles.front = {{"track_width_in", w1}, {"assembly_weight_lb", axawt1},
                   {"right", side(wr1, skr1, csr1, tkr1, ctr1)}, {"left", side(wl1, skl1, csl1, tkl1, ctl1)}};
    axles.rear = {{"track_width_in", w2}, {"assembly_weight_lb", axawt2},
                  {"right", side(wr2, skr2, csr2, tkr2, ctr2)}, {"left", side(wl2, skl2, csl2, tkl2, ctl2)}};
    axles.pavement = {{"front", {{"right", pavement(pkr1, cpr1, pvr1)}, {"left", pavement(pkl1, cpl1, pvl1)}}},
                      {"rear", {{"right", pavement(pkr2, cpr2, pvr2)}, {"left", pavement(pkl2, cpl2, pvl2)}}}};
    return axles;
}

DeckCase read_case(CardReader& r) {
    DeckCase c;
    auto note = [&](const std::string& s) { c.notes.push_back(s); };
    const std::size_t first_line = r.line() + 1;
    // Card 1: BMPWDT (dead), NREC, DSPACE, NLCROS, NRCRDI, NRCRDF
    r.card("card 1");
    const std::size_t card1_line = r.line();  // DSPACE and NREC are checked after the crossing cards
    const double card1_bump_width = r.real(1, 10, 2, "BMPWDT");
    long long nrec = r.integer(11, 10, "NREC");
    const double dspace = r.real(21, 10, 2, "DSPACE");
    const long long nlcros = r.integer(31, 10, "NLCROS");
    if (card1_bump_width != 0.0) note("card 1 BMPWDT is not used by the listing (card 29's is)");
    json crossing;
    if (nlcros != 0) crossing = read_crossing(r, dspace, card1_line, nrec);
    if (nrec == 0) {
        r.fail_at(card1_line, "card 1: NREC = 0 selects a natural profile on tape 10, which is not part of the card deck; "
               "convert it to CSV or HDF5 and give profile.measured.file");
    }
    if (nrec < 0) r.fail_at(card1_line, "card 1: NREC < 0 re-reads a profile tape left by an earlier run; not supported");
    check_range(r, card1_line, "DSPACE", dspace, "profile.spacing_in");
    // READIN: cards 4-28
    r.card("card 4");
    const long long naxl = r.integer(1, 10, "NAXL");
    const long long iexcit = r.integer(11, 10, "IEXCIT");
    if (naxl != 2) note("card 4 NAXL = " + std::to_string(naxl) + " ignored: the model has two axles");
    if (iexcit != 3) note("card 4 IEXCIT = " + std::to_string(iexcit) + " ignored (the listing expects 3)");
    r.card("card 5");  // DSTR, DSTL, AMPR, AMPL, SPACER, SPACEL, WLR, WLL: printed only
    r.card("card 6");  // V: overwritten from SPEED by DRIVER
    r.card("card 7");
    const double clotol = r.real(1, 10, 3, "CLOTOL");
    const double tlim = r.real(11, 10, 3, "TLIM");
    check_range(r, r.line(), "CLOTOL", clotol, "solver.tolerance");
    check_range(r, r.line(), "TLIM", tlim, "time_limit_s");
    r.card("card 8");
    const double x12 = r.real(1, 10, 3, "X1(2)");
    const double wheelbase = std::abs(x12);
    check_range(r, r.line(), "|X1(2)|", wheelbase, "vehicle.wheelbase_in");
    note("card 8 X1(2) = " + number_text(x12) + " in read as a wheelbase of " + number_text(wheelbase) +
         " in with the rear axle trailing the front (the listing's sign convention, notes item 7)");
    const AxleCards axles = read_axle_cards(r);
    const std::string title = trim(r.card("card 27").substr(0, 64));
    const std::string vehicle_class = trim(r.card("card 28").substr(0, 32));
    // Card 29: SPEED, STRBMP, BMPHT, BMPWDT, BMPSPA, NPTTS (5G10.2, I10)
    r.card("card 29");
    const double speed = r.real(1, 10, 2, "SPEED");
    const double strbmp = r.real(11, 10, 2, "STRBMP");
    const double bmpht = r.real(21, 10, 2, "BMPHT");
    const double bmpwdt = r.real(31, 10, 2, "BMPWDT");
    const double bmpspa = r.real(41, 10, 2, "BMPSPA");
    check_range(r, r.line(), "SPEED", speed, "speed_mph");

    json in;
    in["title"] = title;
    in["vehicle"] = {
        {"name", vehicle_class},
        {"wheelbase_in", wheelbase},
        {"front", axles.front},
        {"rear", axles.rear}};
    in["pavement"] = axles.pavement;
    if (!crossing.is_null()) in["crossing"] = crossing;
    // FBUMP is active when STRBMP > 0, BMPWDT != 0 and NMBMPS != 0; NMBMPS is forced to 4 (NREC != 0).
    if (strbmp > 0.0 && bmpwdt != 0.0) {
        check_range(r, r.line(), "BMPWDT", bmpwdt, "bumps.width_in");
        check_range(r, r.line(), "BMPSPA", bmpspa, "bumps.spacing_in");
        in["bumps"] = {{"start_in", strbmp}, {"height_in", bmpht}, {"width_in", bmpwdt}, {"spacing_in", bmpspa}, {"count", 4}};
        note("card 29 bumps: NMBMPS forced to 4 as the main program does whenever NREC != 0");
    }
    in["profile"] = {{"spacing_in", dspace},
                     {"length_in", static_cast<double>(nrec) * static_cast<double>(units::points_per_record) * dspace}};
    in["speed_mph"] = speed;
    in["time_limit_s"] = tlim;
    in["output_every_steps"] = 2;
    in["solver"] = {{"tolerance", clotol}, {"max_passes", 31}};
    note("case from line " + std::to_string(first_line) + ": " + std::to_string(nrec) + " profile records of 750 points; "
         "cards 5-6 and card 7 IFREQ/NBR/NBL, card 29 NPTTS are not used by the listing");
    c.input = std::move(in);
    return c;
}

}  // namespace

std::vector<DeckCase> read_deck(const std::string& text, const std::string& file_name) {
    CardReader reader(text, file_name);
    std::vector<DeckCase> cases;
    while (!reader.at_end()) cases.push_back(read_case(reader));
    if (cases.empty()) throw FileInputError(file_name, "line 1", "empty deck (expected cards 1-29 of at least one case)");
    return cases;
}

json deck_study(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw FileInputError(file.string(), "", "cannot open the deck");
    std::stringstream buffer;
    buffer << in.rdbuf();
    const auto cases = read_deck(buffer.str(), file.string());
    json study;
    study["name"] = file.stem().string();
    study["model"] = "dymol";
    std::string description = "Imported by `sweep import dymol-deck` from " + file.filename().string() + " (" +
                              std::to_string(cases.size()) + (cases.size() == 1 ? " case" : " cases") + ").";
    for (std::size_t k = 0; k < cases.size(); ++k) {
        for (const auto& n : cases[k].notes) description += " Case " + std::to_string(k + 1) + ": " + n + ".";
    }
    study["description"] = description;
    study["base"] = cases.front().input;
    json entries = json::array();
    entries.push_back({{"title", cases.front().input["title"]}});
    for (std::size_t k = 1; k < cases.size(); ++k) {
        json entry = cases[k].input;
        for (const auto& [key, unused] : cases.front().input.items()) {
            if (!entry.contains(key)) entry[key] = nullptr;  // absent in this case: no crossing / no bumps
        }
        entries.push_back(entry);
    }
    study["axes"] = json::array({{{"cases", entries}}});
    study["outputs"] = {{"series", false}};
    return study;
}

}  // namespace sweep::models::dymol
