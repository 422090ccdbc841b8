// `sweep import obs78b-vehicle FILE`: the fixed-format OBS78B vehicle file (Table III.A.1; READ
// order of the listing L1865-1901, formats 4000 = (3A5), 4010 = (10I2), 4020 = (10F7.2)) into the
// vehicle JSON of configs/vehicles/*.json. FORTRAN list semantics: a READ of n items with a format
// of 10 fields per record continues on the next record; blank fields read as 0; an F7.2 field
// without a decimal point has 2 implied decimals.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "models/obstacle/importer.hpp"
#include "sweep/error.hpp"

namespace sweep::obstacle {
namespace {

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
    std::vector<int> integers(std::size_t n, const char* what) {
        std::vector<int> out;
        while (out.size() < n) {
            const std::string& l = next(what);
            for (std::size_t f = 0; f < 10 && out.size() < n; ++f) out.push_back(integer_field(l, f * 2, 2, what));
        }
        return out;
    }
    std::vector<double> reals(std::size_t n, const char* what) {
        std::vector<double> out;
        while (out.size() < n) {
            const std::string& l = next(what);
            for (std::size_t f = 0; f < 10 && out.size() < n; ++f) out.push_back(real_field(l, f * 7, 7, what));
        }
        return out;
    }
    [[noreturn]] void fail(const std::string& message) const {
        throw FileInputError(file_, "line " + std::to_string(line_), message);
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
    const auto hitch = r.reals(2, "REFHT1, HTCHF2");
    const auto sflag = r.integers(n, "SFLAG");
    const auto ip = r.integers(2 * n, "IP");
    const auto ib = r.integers(2 * n, "IB");
    const auto effrad = r.reals(n, "EFFRAD");
    const auto ell = r.reals(n, "ELL");
    const auto bwidth = r.reals(n, "BWIDTH");
    const auto balmu = r.reals(n, "BALMU");
    const auto balmd = r.reals(n, "BALMD");
    const auto equilf = r.reals(n, "EQUILF");
    const auto cgz = r.reals(2, "CGZ1, CGZ2");
    const auto dee = r.reals(4, "DEE1, ZEE1, DEE2, ZEE2");
    const auto deltw = r.reals(2, "DELTW1, DELTW2");
    const auto npts = r.integers(2, "NPTSC1, NPTSC2");
    if (npts[0] < 1 || npts[0] > 15) r.fail("NPTSC1 = " + std::to_string(npts[0]) + " (expected 1 to 15)");
    if (nunits == 2 && (npts[1] < 1 || npts[1] > 15)) r.fail("NPTSC2 = " + std::to_string(npts[1]) + " (expected 1 to 15)");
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
        else if (sflag[i] != 0) r.fail("SFLAG(" + std::to_string(i + 1) + ") = " + std::to_string(sflag[i]) + " (expected 0 or 1)");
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
