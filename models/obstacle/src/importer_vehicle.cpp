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

#include "models/obstacle/importer.hpp"
#include "models/obstacle/plugin.hpp"
#include "sweep/error.hpp"
#include "sweep/parameter_builder.hpp"

namespace sweep::obstacle {
namespace {

// The values of one READ, with the line each came from (a READ may span several records).
template <class T>
struct Values {
    std::vector<T> values;
    std::vector<std::size_t> lines;
    const T& operator[](std::size_t i) const { return values[i]; }
};

class CardReader {
public:
    CardReader(const std::string& text, std::string file) : file_(std::move(file)) {
        std::istringstream in(text);
        std::string line;
        while (std::getline(in, line)) {
            if (!line.empty() && line.back() == '\r') line.pop_back();
            lines_.push_back(line);
        }
    }

    std::string title() {
        const std::string& l = next("the title (format 3A5)");
        std::string t = l.substr(0, std::min<std::size_t>(15, l.size()));
        while (!t.empty() && t.back() == ' ') t.pop_back();
        return t;
    }
    Values<int> integers(std::size_t n, const char* what) {
        Values<int> out;
        while (out.values.size() < n) {
            const std::string& l = next(what);
            for (std::size_t f = 0; f < 10 && out.values.size() < n; ++f) {
                out.values.push_back(integer_field(l, f * 2, 2, what));
                out.lines.push_back(line_);
            }
        }
        return out;
    }
    Values<double> reals(std::size_t n, const char* what) {
        Values<double> out;
        while (out.values.size() < n) {
            const std::string& l = next(what);
            for (std::size_t f = 0; f < 10 && out.values.size() < n; ++f) {
                out.values.push_back(real_field(l, f * 7, 7, what));
                out.lines.push_back(line_);
            }
        }
        return out;
    }
    [[noreturn]] void fail(const std::string& message) const { fail_at(line_, message); }
    [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
        throw FileInputError(file_, "line " + std::to_string(line), message);
    }

private:
    const std::string& next(const char* what) {
        if (line_ >= lines_.size()) {
            ++line_;
            fail(std::string("unexpected end of file (expected ") + what + ")");
        }
        return lines_[line_++];
    }
    static std::string field(const std::string& l, std::size_t start, std::size_t width) {
        if (start >= l.size()) return "";
        std::string s = l.substr(start, width);
        const auto a = s.find_first_not_of(' ');
        if (a == std::string::npos) return "";
        return s.substr(a, s.find_last_not_of(' ') - a + 1);
    }
    int integer_field(const std::string& l, std::size_t start, std::size_t width, const char* what) const {
        const std::string s = field(l, start, width);
        if (s.empty()) return 0;
        std::size_t used = 0;
        int v = 0;
        try { v = std::stoi(s, &used); } catch (...) { used = 0; }
        if (used != s.size())
            fail("expected an integer in columns " + std::to_string(start + 1) + "-" + std::to_string(start + width) +
                 " (format I2, " + what + "), got \"" + s + "\"");
        return v;
    }
    double real_field(const std::string& l, std::size_t start, std::size_t width, const char* what) const {
        const std::string s = field(l, start, width);
        if (s.empty()) return 0.0;
        std::size_t used = 0;
        double v = 0.0;
        try { v = std::stod(s, &used); } catch (...) { used = 0; }
        if (used != s.size() || !std::isfinite(v))
            fail("expected a number in columns " + std::to_string(start + 1) + "-" + std::to_string(start + width) +
                 " (format F7.2, " + what + "), got \"" + s + "\"");
        if (s.find('.') == std::string::npos) v /= 100.0;  // F7.2: two implied decimals
        return v;
    }

    std::string file_;
    std::vector<std::string> lines_;
    std::size_t line_ = 0;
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
    static const auto model = sweep::models::make_obstacle_model();
    if (auto why = declare::out_of_range(declare::declaration(model->parameters(), pattern), values[i], name, path))
        r.fail_at(values.lines[i], *why);
}

nlohmann::json flags(int first, int second, bool bogie) {
    if (bogie) return nlohmann::json::array({first != 0, second != 0});
    return first != 0;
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
    if (nunits < 1 || nunits > 2) r.fail("NUNITS = " + std::to_string(nunits) + " (expected 1 or 2)");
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
    const auto sflag = r.integers(n, "SFLAG");
    for (std::size_t i = 0; i < n; ++i) {
        if (sflag[i] != 0 && sflag[i] != 1)
            r.fail_at(sflag.lines[i], "SFLAG(" + std::to_string(i + 1) + ") = " + std::to_string(sflag[i]) + " (expected 0 or 1)");
    }
    const auto ip = r.integers(2 * n, "IP");
    const auto ib = r.integers(2 * n, "IB");
    const auto effrad = r.reals(n, "EFFRAD");
    const auto ell = r.reals(n, "ELL");
    const auto bwidth = r.reals(n, "BWIDTH");
    const auto balmu = r.reals(n, "BALMU");
    const auto balmd = r.reals(n, "BALMD");
    const auto equilf = r.reals(n, "EQUILF");
    for (std::size_t i = 0; i < n; ++i) {  // supports 1, 2: the prime mover's; 3: the trailer's
        const std::string k = index_text(i + 1);
        const std::string pattern = i < 2 ? "vehicle.supports[]" : "vehicle.trailer.support";
        const std::string path = i < 2 ? "vehicle.supports[" + std::to_string(i) + "]" : pattern;
        check_range(r, effrad, i, "EFFRAD" + k, pattern + ".radius_in", path + ".radius_in");
        if (sflag[i] == 1) {
            check_range(r, bwidth, i, "BWIDTH" + k, pattern + ".bogie.width_in", path + ".bogie.width_in");
            check_range(r, balmu, i, "BALMU" + k, pattern + ".bogie.limit_up_deg", path + ".bogie.limit_up_deg");
            check_range(r, balmd, i, "BALMD" + k, pattern + ".bogie.limit_down_deg", path + ".bogie.limit_down_deg");
        }
        check_range(r, equilf, i, "EQUILF" + k, pattern + ".load_lb", path + ".load_lb");
    }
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
    auto profile = [&](int count, const char* what) {
        const auto xy = r.reals(2 * static_cast<std::size_t>(count), what);
        json points = json::array();
        for (int i = 0; i < count; ++i) points.push_back({{"x_in", xy[2 * i]}, {"z_in", xy[2 * i + 1]}});
        return points;
    };
    v["bottom_profile"] = profile(npts[0], "XCLC1, YCLC1 pairs");
    json trailer_profile;
    if (nunits == 2) trailer_profile = profile(npts[1], "XCLC2, YCLC2 pairs");

    auto support = [&](std::size_t i, const char* name) {
        const bool bogie = sflag[i] == 1;
        json s = {{"name", name}, {"x_in", ell[i]}, {"radius_in", effrad[i]}, {"load_lb", equilf[i]},
                  {"powered", flags(ip[2 * i], ip[2 * i + 1], bogie)}, {"braked", flags(ib[2 * i], ib[2 * i + 1], bogie)}};
        if (bogie) s["bogie"] = {{"width_in", bwidth[i]}, {"limit_up_deg", balmu[i]}, {"limit_down_deg", balmd[i]}};
        return s;
    };
    v["type"] = nveh == 0 ? "tracked" : "wheeled";
    if (nveh == 0) v["track"] = nfl == 0 ? "girderized" : "flexible";
    v["unit_count"] = nunits;
    v["hitch_height_in"] = hitch[0];
    v["cg_height_in"] = cgz[0];
    v["payload"] = {{"weight_lb", deltw[0]}, {"x_in", dee[0]}, {"z_in", dee[1]}};
    v["supports"] = json::array({support(0, "front"), support(1, "rear")});
    if (nunits == 2) {
        v["trailer"] = {{"tongue_weight_lb", hitch[1]}, {"cg_height_in", cgz[1]},
                        {"payload", {{"weight_lb", deltw[1]}, {"x_in", dee[2]}, {"z_in", dee[3]}}},
                        {"support", support(2, "trailer")}, {"bottom_profile", trailer_profile}};
    }
    if (nveh == 0) {  // TEXT Table III.A.1 line 19 (the READ statement is lost in the OCR)
        const auto sf = r.integers(6, "SFLAG, IP, IB of supports 4 and 5");
        const auto sp = r.reals(6, "ELL, ZS, EFFRAD of supports 4 and 5");
        for (std::size_t k = 0; k < 2; ++k) {
            const std::string j = index_text(k + 4), path = "vehicle.spridlers[" + std::to_string(k) + "]";
            check_range(r, sp, 3 * k + 1, "ZS" + j, "vehicle.spridlers[].z_in", path + ".z_in");
            check_range(r, sp, 3 * k + 2, "EFFRAD" + j, "vehicle.spridlers[].radius_in", path + ".radius_in");
        }
        v["spridlers"] = json::array();
        for (int k = 0; k < 2; ++k)
            v["spridlers"].push_back({{"name", k == 0 ? "front sprocket/idler" : "rear sprocket/idler"},
                                      {"x_in", sp[3 * k]}, {"z_in", sp[3 * k + 1]}, {"radius_in", sp[3 * k + 2]},
                                      {"powered", sf[3 * k + 1] != 0}, {"braked", sf[3 * k + 2] != 0}});
    }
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

}  // namespace sweep::obstacle
