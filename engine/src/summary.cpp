#include "sweep/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <unordered_map>

#include "runs_reader.hpp"
#include "sweep/error.hpp"

namespace sweep {
namespace {

constexpr std::uint64_t chunk_rows = 1 << 16;
constexpr std::size_t bins = 2048;
constexpr std::size_t collect_limit = 1 << 16;  // values of one bin kept to sort
constexpr int max_refinements = 8;

struct Stat {
    enum Kind { count, min, max, mean, std, percentile } kind;
    double q = 0.0;  // percentile / 100
};

Stat parse_stat(const std::string& path, const std::string& text) {
    static const std::vector<std::pair<std::string, Stat::Kind>> names = {
        {"count", Stat::count}, {"min", Stat::min}, {"max", Stat::max}, {"mean", Stat::mean}, {"std", Stat::std}};
    for (const auto& [name, kind] : names) {
        if (text == name) return {kind};
    }
    if (text.size() > 1 && text[0] == 'p' && text.find_first_not_of("0123456789.", 1) == std::string::npos) {
        const double percent = std::atof(text.c_str() + 1);
        if (percent >= 0.0 && percent <= 100.0) return {Stat::percentile, percent / 100.0};
    }
    throw FileInputError(
        path, "",
        "--stat \"" + text +
            "\": unknown statistic (expected count, min, max, mean, std or pNN with NN a percent in [0, 100], e.g. p05, p50, p99.9)");
}

// One group's values of one output: moments in pass 1, then the order statistics percentiles need.
struct Moments {
    std::uint64_t n = 0;
    double min = INFINITY, max = -INFINITY, mean = 0.0, m2 = 0.0;
    void add(double v) {
        ++n;
        min = std::min(min, v);
        max = std::max(max, v);
        const double before = mean;
        mean += (v - before) / static_cast<double>(n);
        m2 += (v - before) * (v - mean);
    }
};

// The rank-th smallest value (0-based) of a group's output, found by narrowing [lo, hi] one
// histogram pass at a time until its bin is small enough to sort.
struct Target {
    std::size_t cell = 0;                         // group * outputs + output
    std::uint64_t original_rank = 0;              // among the group's values
    std::uint64_t rank = 0;                       // within the values inside the current interval
    std::vector<std::pair<double, double>> path;  // (lo, width) of each refinement so far
    std::vector<std::uint64_t> chosen;            // the bin taken at each refinement
    std::vector<std::uint64_t> hist;
    std::vector<double> collected;
    bool collecting = false, done = false;
    double value = NAN;

    bool inside(double v) const {
        for (std::size_t i = 0; i < chosen.size(); ++i) {
            if (bin_of(v, path[i]) != chosen[i]) return false;
        }
        return true;
    }
    static std::uint64_t bin_of(double v, std::pair<double, double> lw) {
        if (lw.second <= 0.0) return 0;
        const double b = std::floor((v - lw.first) / lw.second);
        return static_cast<std::uint64_t>(std::clamp(b, 0.0, static_cast<double>(bins - 1)));
    }
};

struct Grouping {
    std::vector<std::string> by;
    std::vector<bool> by_string;
    std::unordered_map<std::string, std::size_t> index;
    std::vector<std::vector<nlohmann::json>> keys;
};

class Summarizer {
public:
    Summarizer(const SummaryRequest& request, const RunsReader& file) : r_(request), file_(file) {
        for (const auto& s : request.stats) stats_.push_back(parse_stat(file.path().string(), s));
        for (const auto& b : request.by) {
            if (!file.columns().count(b)) {
                std::string known;
                for (const auto& [name, info] : file.columns()) known += (known.empty() ? "" : ", ") + name;
                throw FileInputError(file.path().string(), "", "--by \"" + b + "\": no such column (expected one of: " + known + ")");
            }
            g_.by.push_back(b);
            g_.by_string.push_back(file.columns().at(b).is_string);
        }
        for (const auto& o : request.of) file.require_numeric(o, "--of", "");
    }

    SummaryReport run();

private:
    const SummaryRequest& r_;
    const RunsReader& file_;
    std::vector<Stat> stats_;
    Grouping g_;
    std::vector<Moments> moments_;  // [group * outputs + output]
    std::vector<Target> targets_;
    std::uint64_t used_ = 0;
    bool approximate_ = false;

    template <class Visit>
    void scan(bool assign_groups, Visit&& visit);
    void plan_targets();
    bool refine_pass();
    double percentile(std::size_t cell, double q) const;
};

template <class Visit>
void Summarizer::scan(bool assign_groups, Visit&& visit) {
    std::vector<std::int8_t> status;
    std::vector<std::vector<double>> by_numbers(g_.by.size()), of(r_.of.size());
    std::vector<std::vector<std::string>> by_strings(g_.by.size());
    std::string key;
    for (std::uint64_t first = 0; first < file_.rows(); first += chunk_rows) {
        const std::uint64_t n = std::min(chunk_rows, file_.rows() - first);
        file_.status(first, n, status);
        for (std::size_t b = 0; b < g_.by.size(); ++b) {
            if (g_.by_string[b])
                by_strings[b] = file_.strings(g_.by[b], first, n);
            else
                file_.numbers(g_.by[b], first, n, by_numbers[b]);
        }
        for (std::size_t o = 0; o < r_.of.size(); ++o) file_.numbers(r_.of[o], first, n, of[o]);
        for (std::uint64_t i = 0; i < n; ++i) {
            if (status[i] != 0 && !(r_.include_flagged && status[i] == 3)) continue;
            if (assign_groups) ++used_;
            key.clear();
            for (std::size_t b = 0; b < g_.by.size(); ++b) {
                if (g_.by_string[b])
                    key += by_strings[b][i] + '\0';
                else
                    key.append(reinterpret_cast<const char*>(&by_numbers[b][i]), sizeof(double));
            }
            auto it = g_.index.find(key);
            if (it == g_.index.end()) {
                if (!assign_groups) continue;  // cannot happen: the file is read only
                if (g_.keys.size() == max_summary_groups) {
                    throw FileInputError(file_.path().string(), "",
                                         "--by: more than " + std::to_string(max_summary_groups) +
                                             " groups (expected columns with a few values each: grid axes, cases)");
                }
                std::vector<nlohmann::json> values;
                for (std::size_t b = 0; b < g_.by.size(); ++b) {
                    values.emplace_back(g_.by_string[b] ? nlohmann::json(by_strings[b][i]) : nlohmann::json(by_numbers[b][i]));
                }
                it = g_.index.emplace(key, g_.keys.size()).first;
                g_.keys.push_back(std::move(values));
                moments_.resize(g_.keys.size() * r_.of.size());
            }
            for (std::size_t o = 0; o < r_.of.size(); ++o) {
                if (std::isfinite(of[o][i])) visit(it->second * r_.of.size() + o, of[o][i]);
            }
        }
    }
}

// The order statistics each percentile needs: ranks floor(q (n-1)) and the one above it.
void Summarizer::plan_targets() {
    for (std::size_t cell = 0; cell < moments_.size(); ++cell) {
        const auto& m = moments_[cell];
        if (m.n == 0) continue;
        std::vector<std::uint64_t> ranks;
        for (const auto& st : stats_) {
            if (st.kind != Stat::percentile) continue;
            const auto k = static_cast<std::uint64_t>(std::floor(st.q * static_cast<double>(m.n - 1)));
            ranks.push_back(k);
            ranks.push_back(std::min(k + 1, m.n - 1));
        }
        std::sort(ranks.begin(), ranks.end());
        ranks.erase(std::unique(ranks.begin(), ranks.end()), ranks.end());
        for (auto rank : ranks) {
            Target t;
            t.cell = cell;
            t.rank = rank;
            t.original_rank = rank;
            if (m.max <= m.min)
                t.done = true, t.value = m.min;
            else if (m.n <= collect_limit)
                t.collecting = true;
            else
                t.path.push_back({m.min, (m.max - m.min) / static_cast<double>(bins)}), t.hist.assign(bins, 0);
            targets_.push_back(std::move(t));
        }
    }
    if (targets_.size() > 4 * max_summary_groups) {
        throw FileInputError(file_.path().string(), "",
                             "--stat: percentiles of " + std::to_string(moments_.size()) +
                                 " group outputs need too many passes' worth of state; summarize fewer groups or outputs");
    }
}

// One pass over the file: every unfinished target either histograms its interval (then narrows
// to the bin holding its rank) or collects and sorts its values. Returns whether any is left.
bool Summarizer::refine_pass() {
    std::vector<std::vector<std::size_t>> by_cell(moments_.size());
    for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (!targets_[t].done) by_cell[targets_[t].cell].push_back(t);
    }
    scan(false, [&](std::size_t cell, double v) {
        for (auto t : by_cell[cell]) {
            auto& target = targets_[t];
            if (!target.inside(v)) continue;
            if (target.collecting)
                target.collected.push_back(v);
            else
                ++target.hist[Target::bin_of(v, target.path.back())];
        }
    });
    bool left = false;
    for (auto& t : targets_) {
        if (t.done) continue;
        if (t.collecting) {
            std::nth_element(t.collected.begin(), t.collected.begin() + static_cast<std::ptrdiff_t>(t.rank), t.collected.end());
            t.value = t.collected[t.rank];
            t.done = true;
            t.collected = {};
            continue;
        }
        std::uint64_t below = 0, b = 0;
        while (b + 1 < bins && below + t.hist[b] <= t.rank) below += t.hist[b++];
        const auto [lo, width] = t.path.back();
        t.chosen.push_back(b);
        t.rank -= below;
        const double bin_lo = lo + static_cast<double>(b) * width;
        if (t.hist[b] <= collect_limit) {
            t.collecting = true;
        } else if (static_cast<int>(t.path.size()) >= max_refinements || bin_lo + width / static_cast<double>(bins) <= bin_lo) {
            t.value = bin_lo + width * (static_cast<double>(t.rank) + 0.5) / static_cast<double>(t.hist[b]);  // crowded: interpolate
            t.done = true;
            approximate_ = true;
        } else {
            t.path.push_back({bin_lo, width / static_cast<double>(bins)});
        }
        if (!t.done) t.hist.assign(t.collecting ? 0 : bins, 0);
        left = left || !t.done;
    }
    return left;
}

double Summarizer::percentile(std::size_t cell, double q) const {
    const auto n = moments_[cell].n;
    if (n == 0) return NAN;
    const double pos = q * static_cast<double>(n - 1);
    const auto k = static_cast<std::uint64_t>(std::floor(pos));
    const auto at = [&](std::uint64_t rank) -> double {  // targets_ are in (cell, rank) order
        const auto it = std::lower_bound(targets_.begin(), targets_.end(), std::make_pair(cell, rank),
                                         [](const Target& t, const auto& key) { return std::make_pair(t.cell, t.original_rank) < key; });
        return it != targets_.end() && it->cell == cell && it->original_rank == rank ? it->value : NAN;
    };
    const double lo = at(k), hi = at(std::min(k + 1, n - 1));
    return lo + (pos - static_cast<double>(k)) * (hi - lo);
}

SummaryReport Summarizer::run() {
    scan(true, [&](std::size_t cell, double v) { moments_[cell].add(v); });
    const bool percentiles = std::any_of(stats_.begin(), stats_.end(), [](const Stat& s) { return s.kind == Stat::percentile; });
    if (percentiles) {
        plan_targets();
        while (refine_pass()) {}
    }
    SummaryReport report{r_.by, r_.of, r_.stats, {}, file_.rows(), used_, approximate_};
    std::vector<std::size_t> order(g_.keys.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g_.keys[a] < g_.keys[b]; });
    for (auto g : order) {
        GroupSummary group{g_.keys[g], {}};
        for (std::size_t o = 0; o < r_.of.size(); ++o) {
            const std::size_t cell = g * r_.of.size() + o;
            const auto& m = moments_[cell];
            std::vector<double> row;
            for (const auto& st : stats_) {
                switch (st.kind) {
                case Stat::count: row.push_back(static_cast<double>(m.n)); break;
                case Stat::min: row.push_back(m.n ? m.min : NAN); break;
                case Stat::max: row.push_back(m.n ? m.max : NAN); break;
                case Stat::mean: row.push_back(m.n ? m.mean : NAN); break;
                case Stat::std: row.push_back(m.n > 1 ? std::sqrt(m.m2 / static_cast<double>(m.n - 1)) : NAN); break;
                case Stat::percentile: row.push_back(percentile(cell, st.q)); break;
                }
            }
            group.values.push_back(std::move(row));
        }
        report.groups.push_back(std::move(group));
    }
    return report;
}

}  // namespace

SummaryReport summarize_results(const SummaryRequest& request) {
    const RunsReader file(request.results);
    Summarizer summarizer(request, file);
    return summarizer.run();
}

}  // namespace sweep
