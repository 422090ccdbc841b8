// compare() and report() (see compare.hpp).
#include "compare.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>

namespace golden {
namespace {

std::string shown(double v) { return std::isnan(v) ? "nan" : format_value(v) + " (" + hex_value(v) + ")"; }

std::string digest_text(const Series& s) {
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(s.hash));
    return std::to_string(s.count) + " values, digest " + hash;
}

template <class T>
std::map<std::string, const T*> by_name(const std::vector<T>& items) {
    std::map<std::string, const T*> out;
    for (const T& item : items) out.emplace(item.name, &item);
    return out;
}

// Whether both lists name the same items in the same order (the usual case: then no lookup).
template <class T>
bool same_names(const std::vector<T>& a, const std::vector<T>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
        if (a[k].name != b[k].name) return false;
    return true;
}

// Calls same(stored, current) for each stored item with a current one of its name, missing(stored)
// for the others, then extra(current) for each current item without a stored one.
template <class T, class Same, class Missing, class Extra>
void match(const std::vector<T>& stored, const std::vector<T>& current, Same same, Missing missing, Extra extra) {
    if (same_names(stored, current)) {
        for (std::size_t k = 0; k < stored.size(); ++k) same(stored[k], current[k]);
        return;
    }
    const auto now = by_name(current);
    for (const T& item : stored) {
        const auto it = now.find(item.name);
        if (it == now.end()) missing(item);
        else same(item, *it->second);
    }
    const auto before = by_name(stored);
    for (const T& item : current)
        if (!before.count(item.name)) extra(item);
}

void compare_series(const Series& a, const Series& b, const std::string& case_name, std::vector<Difference>& out) {
    const std::string what = "series " + a.name;
    if (a.digest || b.digest) {  // one of them only a digest: the digests decide
        if (a.count != b.count || a.hash != b.hash)
            out.push_back({a.line, case_name, what + (a.digest ? " (digest)" : ""),
                           (a.digest ? "" : "full, ") + digest_text(a), (b.digest ? "" : "full, ") + digest_text(b)});
        return;
    }
    if (a.values.size() != b.values.size())
        out.push_back({a.line, case_name, what + " length", std::to_string(a.values.size()), std::to_string(b.values.size())});
    const std::size_t n = std::min(a.values.size(), b.values.size());
    std::size_t changed = 0, first = n;
    for (std::size_t k = 0; k < n; ++k)
        if (!same_value(a.values[k], b.values[k])) {
            if (changed++ == 0) first = k;
        }
    if (changed == 0) return;
    std::string label = what + "[" + std::to_string(first) + "]";
    if (changed > 1) label += " (" + std::to_string(changed) + " of " + std::to_string(n) + " values differ)";
    out.push_back({a.line + 1 + static_cast<int>(first), case_name, label, shown(a.values[first]), shown(b.values[first])});
}

void compare_records(const Record& a, const Record& b, std::vector<Difference>& out) {
    if (a.outcome != b.outcome) out.push_back({a.outcome_line, a.name, "outcome", a.outcome, b.outcome});
    if (a.message != b.message) out.push_back({a.message_line, a.name, "message", '"' + a.message + '"', '"' + b.message + '"'});
    match(
        a.scalars, b.scalars,
        [&](const Scalar& s, const Scalar& c) {
            if (!same_value(s.value, c.value)) out.push_back({s.line, a.name, s.name, shown(s.value), shown(c.value)});
        },
        [&](const Scalar& s) { out.push_back({s.line, a.name, s.name, shown(s.value), "(no such output)"}); },
        [&](const Scalar& c) { out.push_back({0, a.name, c.name, "(not in the answer file)", shown(c.value)}); });
    match(
        a.series, b.series, [&](const Series& s, const Series& c) { compare_series(s, c, a.name, out); },
        [&](const Series& s) { out.push_back({s.line, a.name, "series " + s.name, digest_text(s), "(no such series)"}); },
        [&](const Series& c) { out.push_back({0, a.name, "series " + c.name, "(not in the answer file)", digest_text(c)}); });
}

}  // namespace

bool same_value(double stored, double current) {
    if (std::isnan(stored) && std::isnan(current)) return true;
    return std::bit_cast<std::uint64_t>(stored) == std::bit_cast<std::uint64_t>(current);
}

std::vector<Difference> compare(const AnswerFile& stored, const AnswerFile& current) {
    std::vector<Difference> out;
    match(
        stored.records, current.records, [&](const Record& s, const Record& c) { compare_records(s, c, out); },
        [&](const Record& s) { out.push_back({s.line, s.name, "case", "present", "(not run any more)"}); },
        [&](const Record& c) { out.push_back({0, c.name, "case", "(not in the answer file)", "present"}); });
    return out;
}

std::string report(const std::string& file, const std::vector<Difference>& differences, std::size_t max_shown) {
    std::string out;
    for (std::size_t k = 0; k < differences.size() && k < max_shown; ++k) {
        const Difference& d = differences[k];
        out += file + ":" + std::to_string(d.line) + ": case " + d.case_name + ": " + d.what + ": stored " + d.stored +
               ", current " + d.current + "\n";
    }
    out += std::to_string(differences.size()) + (differences.size() == 1 ? " difference" : " differences") + " in " + file;
    if (differences.size() > max_shown) out += " (first " + std::to_string(max_shown) + " shown)";
    out += "\n";
    return out;
}

}  // namespace golden
