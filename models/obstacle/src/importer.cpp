// `sweep import obs78b-vehicle FILE`: the fixed-format OBS78B vehicle file (Table III.A.1; READ
// order of the listing L1865-1901, formats 4000 = (3A5), 4010 = (10I2), 4020 = (10F7.2)) into the
// vehicle JSON of configs/vehicles/*.json. FORTRAN list semantics: a READ of n items with a format
// of 10 fields per record continues on the next record; blank fields read as 0; an F7.2 field
// without a decimal point has 2 implied decimals.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "models/common/fortran_cards.hpp"
#include "models/obstacle/declarations.hpp"
#include "models/obstacle/importer.hpp"
#include "sweep/error.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::models::obstacle {
namespace {

namespace fortran = sweep::models::fortran;

// The values of one READ, with the line each came from (a READ may span several records).
template <class T>
struct Values {
    std::vector<T> values;
    std::vector<std::size_t> lines;
    const T& operator[](std::size_t i) const { return values[i]; }
};

// The vehicle file's READs: format 3A5 for the title, 10I2 and 10F7.2 for the numbers, a READ of
// more values than one record holds continuing on the next. Blanks inside a field are refused.
class CardReader {
public:
    CardReader(const std::string& text, std::string file) : deck_(text, std::move(file)) {}

    std::string title() {
        const std::string& l = next("the title (format 3A5)");
        return std::string(trailing_blanks_removed(fortran::field(l, 1, 15)));
    }
    Values<int> integers(std::size_t n, const char* what) {
        return read<int>(n, 2, what, [&](const std::string& l, int first) { return integer_field(l, first, 2, what); });
    }
    Values<double> reals(std::size_t n, const char* what) {
        return read<double>(n, 7, what, [&](const std::string& l, int first) { return real_field(l, first, 7, what); });
    }
    [[noreturn]] void fail(const std::string& message) const { deck_.fail(message); }
    [[noreturn]] void fail_at(std::size_t line, const std::string& message) const { deck_.fail_at(line, message); }

private:
    // n values of 10 fields of `width` per record, continued on the next record.
    template <class T, class Field>
    Values<T> read(std::size_t n, int width, const char* what, Field field_value) {
        Values<T> out;
        while (out.values.size() < n) {
            const std::string& l = next(what);
            for (int f = 0; f < 10 && out.values.size() < n; ++f) {
                out.values.push_back(field_value(l, 1 + width * f));
                out.lines.push_back(deck_.line());
            }
        }
        return out;
    }
    static std::string_view trailing_blanks_removed(std::string_view s) {
        while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
        return s;
    }
    const std::string& next(const char* what) {
        if (deck_.exhausted()) deck_.fail_at(deck_.line() + 1, std::string("unexpected end of file (expected ") + what + ")");
        return deck_.next();
    }
    [[noreturn]] void fail_field(const std::string& l, int first, int width, const char* expected, const char* format,
                                 const char* what) const {
        fail(std::string("expected ") + expected + " in columns " + std::to_string(first) + "-" +
             std::to_string(first + width - 1) + " (format " + format + ", " + what + "), got \"" +
             std::string(fortran::trimmed(fortran::field(l, first, width))) + "\"");
    }
    int integer_field(const std::string& l, int first, int width, const char* what) const {
        const auto v = fortran::read_integer(fortran::field(l, first, width), fortran::Blanks::rejected);
        if (!v) fail_field(l, first, width, "an integer", "I2", what);
        return static_cast<int>(*v);
    }
    double real_field(const std::string& l, int first, int width, const char* what) const {
        const auto v = fortran::read_real(fortran::field(l, first, width), 2, fortran::Blanks::rejected);
        if (!v || !std::isfinite(*v)) fail_field(l, first, width, "a number", "F7.2", what);
        return *v;
    }

    fortran::CardDeck deck_;
};

// "(3)": a FORTRAN array index.
std::string index_text(std::size_t i) {
    std::string s(1, '(');
    s += std::to_string(i);
    s += ')';
    return s;
}

// The range `sweep models obstacle` declares for `pattern` ("vehicle.supports[].radius_in"): an
// imported file is held to the bounds a study is, at the line the value was read from.
void check_range(const CardReader& r, const Values<double>& values, std::size_t i, const std::string& name,
                 std::string_view pattern, const std::string& path) {
    if (auto why = declare::out_of_range(declare::declaration(declared_parameters(), pattern), values[i], name, path))
        r.fail_at(values.lines[i], *why);
}

nlohmann::json flags(int first, int second, bool bogie) {
    if (bogie) return nlohmann::json::array({first != 0, second != 0});
    return first != 0;
}

// The per-support READs SFLAG .. EQUILF, each value held to its declared range.
struct Supports {
    Values<int> sflag, ip, ib;
    Values<double> effrad, ell, bwidth, balmu, balmd, equilf;

    nlohmann::json at(std::size_t i, const char* name) const {
        const bool bogie = sflag[i] == 1;
        nlohmann::json s = {{"name", name},
                            {"x_in", ell[i]},
                            {"radius_in", effrad[i]},
                            {"load_lb", equilf[i]},
                            {"powered", flags(ip[2 * i], ip[2 * i + 1], bogie)},
                            {"braked", flags(ib[2 * i], ib[2 * i + 1], bogie)}};
        if (bogie) s["bogie"] = {{"width_in", bwidth[i]}, {"limit_up_deg", balmu[i]}, {"limit_down_deg", balmd[i]}};
        return s;
    }
};

Supports read_supports(CardReader& r, std::size_t n) {
    Supports s;
    s.sflag = r.integers(n, "SFLAG");
    for (std::size_t i = 0; i < n; ++i) {
        if (s.sflag[i] != 0 && s.sflag[i] != 1)
            r.fail_at(s.sflag.lines[i],
                      "SFLAG(" + std::to_string(i + 1) + ") = " + std::to_string(s.sflag[i]) + " (expected 0 or 1)");
    }
    s.ip = r.integers(2 * n, "IP");
    s.ib = r.integers(2 * n, "IB");
    s.effrad = r.reals(n, "EFFRAD");
    s.ell = r.reals(n, "ELL");
    s.bwidth = r.reals(n, "BWIDTH");
    s.balmu = r.reals(n, "BALMU");
    s.balmd = r.reals(n, "BALMD");
    s.equilf = r.reals(n, "EQUILF");
    for (std::size_t i = 0; i < n; ++i) {  // supports 1, 2: the prime mover's; 3: the trailer's
        const std::string k = index_text(i + 1);
        const std::string pattern = i < 2 ? "vehicle.supports[]" : "vehicle.trailer.support";
        const std::string path = i < 2 ? "vehicle.supports[" + std::to_string(i) + "]" : pattern;
        check_range(r, s.effrad, i, "EFFRAD" + k, pattern + ".radius_in", path + ".radius_in");
        if (s.sflag[i] == 1) {
            check_range(r, s.bwidth, i, "BWIDTH" + k, pattern + ".bogie.width_in", path + ".bogie.width_in");
            check_range(r, s.balmu, i, "BALMU" + k, pattern + ".bogie.limit_up_deg", path + ".bogie.limit_up_deg");
            check_range(r, s.balmd, i, "BALMD" + k, pattern + ".bogie.limit_down_deg", path + ".bogie.limit_down_deg");
        }
        check_range(r, s.equilf, i, "EQUILF" + k, pattern + ".load_lb", path + ".load_lb");
    }
    return s;
}

nlohmann::json read_profile(CardReader& r, int count, const char* what) {
    const auto xy = r.reals(2 * static_cast<std::size_t>(count), what);
    nlohmann::json points = nlohmann::json::array();
    for (int i = 0; i < count; ++i) points.push_back({{"x_in", xy[2 * i]}, {"z_in", xy[2 * i + 1]}});
    return points;
}

// TEXT Table III.A.1 line 19 (the READ statement is lost in the OCR): a tracked vehicle's
// sprockets and idlers, supports 4 and 5.
nlohmann::json read_spridlers(CardReader& r) {
    const auto sf = r.integers(6, "SFLAG, IP, IB of supports 4 and 5");
    const auto sp = r.reals(6, "ELL, ZS, EFFRAD of supports 4 and 5");
    for (std::size_t k = 0; k < 2; ++k) {
        const std::string j = index_text(k + 4), path = "vehicle.spridlers[" + std::to_string(k) + "]";
        check_range(r, sp, 3 * k + 1, "ZS" + j, "vehicle.spridlers[].z_in", path + ".z_in");
        check_range(r, sp, 3 * k + 2, "EFFRAD" + j, "vehicle.spridlers[].radius_in", path + ".radius_in");
    }
    nlohmann::json spridlers = nlohmann::json::array();
    for (int k = 0; k < 2; ++k)
        spridlers.push_back({{"name", k == 0 ? "front sprocket/idler" : "rear sprocket/idler"},
                             {"x_in", sp[3 * k]}, {"z_in", sp[3 * k + 1]}, {"radius_in", sp[3 * k + 2]},
                             {"powered", sf[3 * k + 1] != 0}, {"braked", sf[3 * k + 2] != 0}});
    return spridlers;
}

}  // namespace

nlohmann::json read_obs78b_vehicle(const std::string& text, const std::string& file) {
    CardReader r(text, file);
    using nlohmann::json;
    json v;
    v["title"] = r.title();
    v["label"] = "imported from an OBS78B vehicle file";
    v["source"] = file;
    v["units"] = {{"length", "in"}, {"force", "lb"}, {"angle", "deg"}};
    const auto head = r.integers(4, "NUNITS, NSUSP, NVEH, NFL");
    const int nunits = head[0], nsusp = head[1], nveh = head[2], nfl = head[3];
    if (auto why = declare::out_of_range(declare::declaration(declared_parameters(), "vehicle.unit_count"), nunits, "NUNITS",
                                         "vehicle.unit_count"))
        r.fail(*why);
    if (nsusp != nunits + 1)
        r.fail("NSUSP = " + std::to_string(nsusp) + " (expected " + std::to_string(nunits + 1) + " for NUNITS = " +
               std::to_string(nunits) + ")");
    const std::size_t n = static_cast<std::size_t>(nsusp);
    const bool trailer = nunits == 2;
    // Each value is held to the range `sweep models obstacle` declares for it, at the line it was read
    // from; the rules between values (profile order, support placement) are check()'s.
    const auto hitch = r.reals(2, "REFHT1, HTCHF2");
    check_range(r, hitch, 0, "REFHT1", "vehicle.hitch_height_in", "vehicle.hitch_height_in");
    if (trailer) check_range(r, hitch, 1, "HTCHF2", "vehicle.trailer.tongue_weight_lb", "vehicle.trailer.tongue_weight_lb");
    const Supports supports = read_supports(r, n);
    const auto cgz = r.reals(2, "CGZ1, CGZ2");
    check_range(r, cgz, 0, "CGZ1", "vehicle.cg_height_in", "vehicle.cg_height_in");
    if (trailer) check_range(r, cgz, 1, "CGZ2", "vehicle.trailer.cg_height_in", "vehicle.trailer.cg_height_in");
    const auto dee = r.reals(4, "DEE1, ZEE1, DEE2, ZEE2");
    check_range(r, dee, 1, "ZEE1", "vehicle.payload.z_in", "vehicle.payload.z_in");
    if (trailer) check_range(r, dee, 3, "ZEE2", "vehicle.trailer.payload.z_in", "vehicle.trailer.payload.z_in");
    const auto deltw = r.reals(2, "DELTW1, DELTW2");
    check_range(r, deltw, 0, "DELTW1", "vehicle.payload.weight_lb", "vehicle.payload.weight_lb");
    if (trailer) check_range(r, deltw, 1, "DELTW2", "vehicle.trailer.payload.weight_lb", "vehicle.trailer.payload.weight_lb");
    const auto npts = r.integers(2, "NPTSC1, NPTSC2");
    if (npts[0] < 1 || npts[0] > 15) r.fail("NPTSC1 = " + std::to_string(npts[0]) + " (expected 1 to 15)");
    if (trailer && (npts[1] < 1 || npts[1] > 15)) r.fail("NPTSC2 = " + std::to_string(npts[1]) + " (expected 1 to 15)");
    v["bottom_profile"] = read_profile(r, npts[0], "XCLC1, YCLC1 pairs");
    json trailer_profile;
    if (nunits == 2) trailer_profile = read_profile(r, npts[1], "XCLC2, YCLC2 pairs");

    v["type"] = nveh == 0 ? "tracked" : "wheeled";
    if (nveh == 0) v["track"] = nfl == 0 ? "girderized" : "flexible";
    v["unit_count"] = nunits;
    v["hitch_height_in"] = hitch[0];
    v["cg_height_in"] = cgz[0];
    v["payload"] = {{"weight_lb", deltw[0]}, {"x_in", dee[0]}, {"z_in", dee[1]}};
    v["supports"] = json::array({supports.at(0, "front"), supports.at(1, "rear")});
    if (nunits == 2) {
        v["trailer"] = {{"tongue_weight_lb", hitch[1]}, {"cg_height_in", cgz[1]},
                        {"payload", {{"weight_lb", deltw[1]}, {"x_in", dee[2]}, {"z_in", dee[3]}}},
                        {"support", supports.at(2, "trailer")}, {"bottom_profile", trailer_profile}};
    }
    if (nveh == 0) v["spridlers"] = read_spridlers(r);
    return v;
}

nlohmann::json read_obs78b_vehicle_file(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw FileInputError(file.string(), "", "cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    return read_obs78b_vehicle(text.str(), file.string());
}

sweep::Importer obs78b_vehicle_importer() {
    return {"obs78b-vehicle", "OBS78B fixed-format vehicle file (Table III.A.1) -> obstacle vehicle JSON",
            [](const std::filesystem::path& file) { return read_obs78b_vehicle_file(file); }};
}

}  // namespace sweep::models::obstacle
