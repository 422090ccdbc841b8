// Writing and reading the answer files (format in answer_file.hpp).
#include "answer_file.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <system_error>

#include <nlohmann/json.hpp>

namespace golden {
namespace {

// The words a record line starts with; no scalar may be named like one.
constexpr std::string_view keywords[] = {"case", "outcome", "message", "series", "digest"};

bool is_keyword(std::string_view word) {
    for (std::string_view k : keywords)
        if (word == k) return true;
    return false;
}

std::string_view first_word(std::string_view line, std::string_view& rest) {
    const std::size_t space = line.find(' ');
    if (space == std::string_view::npos) {
        rest = {};
        return line;
    }
    rest = line.substr(space + 1);
    return line.substr(0, space);
}

// Reads the file line by line, keeping the line number for messages.
class Lines {
public:
    Lines(std::string_view text, const std::string& label) : text_(text), label_(label) {}
    bool next(std::string_view& line) {
        if (pos_ >= text_.size()) return false;
        const std::size_t end = text_.find('\n', pos_);
        const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
        line = text_.substr(pos_, stop - pos_);
        pos_ = stop + 1;
        ++number_;
        return true;
    }
    int number() const { return number_; }
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(label_ + ":" + std::to_string(number_) + ": " + what);
    }

private:
    std::string_view text_;
    const std::string& label_;
    std::size_t pos_ = 0;
    int number_ = 0;
};

std::size_t parse_count(std::string_view text, const Lines& lines) {
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc() || end != text.data() + text.size()) lines.fail("expected a count, got '" + std::string(text) + "'");
    return n;
}

double value_at(std::string_view text, const Lines& lines) {
    try {
        return parse_value(text);
    } catch (const std::invalid_argument&) {
        lines.fail("expected a number, got '" + std::string(text) + "'");
    }
}

// "series NAME COUNT" and its COUNT value lines, or "digest NAME COUNT HASH".
Series parse_series(std::string_view keyword, std::string_view rest, Lines& lines) {
    Series s;
    s.line = lines.number();
    s.digest = keyword == "digest";
    std::string_view after;
    s.name = std::string(first_word(rest, after));
    std::string_view tail;
    s.count = parse_count(first_word(after, tail), lines);
    if (s.digest) {
        const auto [end, ec] = std::from_chars(tail.data(), tail.data() + tail.size(), s.hash, 16);
        if (ec != std::errc() || end != tail.data() + tail.size() || tail.size() != 16)
            lines.fail("expected a 16-digit hex digest, got '" + std::string(tail) + "'");
        return s;
    }
    if (!tail.empty()) lines.fail("unexpected text after the count: '" + std::string(tail) + "'");
    s.values.reserve(s.count);
    std::string_view line;
    for (std::size_t k = 0; k < s.count; ++k) {
        if (!lines.next(line)) lines.fail("series " + s.name + " ends after " + std::to_string(k) + " of " + std::to_string(s.count) + " values");
        s.values.push_back(value_at(line, lines));
    }
    s.hash = digest_of(s.values);
    return s;
}

void parse_record_line(Record& r, std::string_view line, Lines& lines) {
    std::string_view rest;
    const std::string_view word = first_word(line, rest);
    if (word == "outcome") {
        r.outcome = std::string(rest);
        r.outcome_line = lines.number();
    } else if (word == "message") {
        r.message_line = lines.number();
        try {
            r.message = nlohmann::json::parse(rest).get<std::string>();
        } catch (const nlohmann::json::exception&) {
            lines.fail("expected a JSON string after 'message'");
        }
    } else if (word == "series" || word == "digest") {
        r.series.push_back(parse_series(word, rest, lines));
    } else {
        if (rest.empty()) lines.fail("expected '<output name> <value>', got '" + std::string(line) + "'");
        r.scalars.push_back({std::string(word), value_at(rest, lines), lines.number()});
    }
}

}  // namespace

std::string format_value(double value) {
    if (std::isnan(value)) return "nan";
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    if (ec != std::errc()) throw std::logic_error("to_chars failed");
    return std::string(buffer, end);
}

double parse_value(std::string_view text) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty())
        throw std::invalid_argument("not a number: '" + std::string(text) + "'");
    return value;
}

std::string hex_value(double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%a", value);
    return buffer;
}

std::uint64_t digest_of(const std::vector<double>& values) {
    std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a offset basis
    for (double v : values) {
        const double canonical = std::isnan(v) ? std::numeric_limits<double>::quiet_NaN() : v;
        std::uint64_t bits = std::bit_cast<std::uint64_t>(canonical);
        for (int byte = 0; byte < 8; ++byte, bits >>= 8) {
            h ^= bits & 0xffu;
            h *= 0x100000001b3ull;  // FNV prime
        }
    }
    return h;
}

Series full_series(std::string name, std::vector<double> values) {
    Series s;
    s.name = std::move(name);
    s.count = values.size();
    s.hash = digest_of(values);
    s.values = std::move(values);
    return s;
}

Series digest_series(std::string name, const std::vector<double>& values) {
    Series s;
    s.name = std::move(name);
    s.digest = true;
    s.count = values.size();
    s.hash = digest_of(values);
    return s;
}

std::string write(const AnswerFile& file) {
    std::string out;
    for (const std::string& h : file.header) out += h.empty() ? "#\n" : "# " + h + "\n";
    for (const Record& r : file.records) {
        out += "\ncase " + r.name + "\n";
        out += "outcome " + r.outcome + "\n";
        out += "message " + nlohmann::json(r.message).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
        for (const Scalar& s : r.scalars) {
            if (is_keyword(s.name) || s.name.find(' ') != std::string::npos)
                throw std::logic_error("output name '" + s.name + "' cannot be written as a scalar line");
            out += s.name + " " + format_value(s.value) + "\n";
        }
        for (const Series& s : r.series) {
            if (s.digest) {
                char hash[17];
                std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(s.hash));
                out += "digest " + s.name + " " + std::to_string(s.count) + " " + hash + "\n";
                continue;
            }
            out += "series " + s.name + " " + std::to_string(s.values.size()) + "\n";
            for (double v : s.values) out += format_value(v) + "\n";
        }
    }
    return out;
}

AnswerFile parse(std::string_view text, const std::string& label) {
    AnswerFile file;
    Lines lines(text, label);
    std::string_view line;
    Record* current = nullptr;
    while (lines.next(line)) {
        if (line.empty()) continue;
        if (line[0] == '#') {
            if (!file.records.empty()) lines.fail("comment lines belong in the header, before the first case");
            file.header.emplace_back(line.size() > 2 ? line.substr(2) : std::string_view{});
            continue;
        }
        std::string_view rest;
        if (first_word(line, rest) == "case") {
            file.records.push_back({});
            current = &file.records.back();
            current->name = std::string(rest);
            current->line = lines.number();
            continue;
        }
        if (!current) lines.fail("expected 'case <name>' before '" + std::string(line) + "'");
        parse_record_line(*current, line, lines);
    }
    return file;
}

}  // namespace golden
