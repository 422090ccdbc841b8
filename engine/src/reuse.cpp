#include "sweep/reuse.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "run_inputs.hpp"
#include "stored_runs.hpp"
#include "sweep/error.hpp"
#include "sweep/runner.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

constexpr std::uint64_t block_rows = 4096;
constexpr std::size_t candidates_per_run = 16;  // distinct stored texts sharing one hash tried

struct Match {
    std::uint64_t run_id = 0, row = 0;  // of this study
    std::size_t source = 0;
    std::uint64_t stored_row = 0;
};

// The stored runs equal to the block's runs: for each, the first source and row whose text equals.
std::vector<Match> match_block(std::vector<StoredRuns>& sources, const std::vector<std::uint64_t>& run_ids,
                               const std::vector<std::uint64_t>& rows, const std::vector<std::string>& texts) {
    std::vector<Match> matches;
    std::vector<bool> found(run_ids.size(), false);
    for (std::size_t k = 0; k < sources.size(); ++k) {
        if (!sources[k].usable()) continue;
        std::vector<std::vector<std::uint64_t>> candidates(run_ids.size());
        std::set<std::uint64_t> wanted;
        for (std::size_t i = 0; i < run_ids.size(); ++i) {
            if (found[i]) continue;
            candidates[i] = sources[k].candidates(run_inputs::hash(texts[i]), candidates_per_run);
            wanted.insert(candidates[i].begin(), candidates[i].end());
        }
        if (wanted.empty()) continue;
        const auto stored = sources[k].texts({wanted.begin(), wanted.end()});
        for (std::size_t i = 0; i < run_ids.size(); ++i) {
            for (auto row : candidates[i]) {
                if (stored.at(row) != texts[i]) continue;  // a hash collision: not this run
                matches.push_back({run_ids[i], rows[i], k, row});
                found[i] = true;
                break;
            }
        }
    }
    return matches;
}

// The matched runs as this study's records, in run_id order.
std::vector<RunRecord> copy_block(std::vector<StoredRuns>& sources, std::vector<Match> matches, const RunPlan& plan) {
    std::vector<RunRecord> out;
    std::sort(matches.begin(), matches.end(),
              [](const Match& a, const Match& b) { return a.source != b.source ? a.source < b.source : a.stored_row < b.stored_row; });
    for (std::size_t lo = 0; lo < matches.size();) {
        std::size_t hi = lo;
        std::vector<std::uint64_t> stored_rows;
        while (hi < matches.size() && matches[hi].source == matches[lo].source) stored_rows.push_back(matches[hi++].stored_row);
        // the same stored run may serve several runs of this study (equal inputs): read it once
        std::vector<std::uint64_t> unique = stored_rows;
        unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
        auto records = sources[matches[lo].source].records(unique);
        for (std::size_t m = lo; m < hi; ++m) {
            const auto at = std::lower_bound(unique.begin(), unique.end(), matches[m].stored_row) - unique.begin();
            RunRecord r = records[static_cast<std::size_t>(at)];
            r.run_id = matches[m].run_id;
            r.point_hash = plan.point_hash(r.run_id);
            out.push_back(std::move(r));
        }
        lo = hi;
    }
    std::sort(out.begin(), out.end(), [](const RunRecord& a, const RunRecord& b) { return a.run_id < b.run_id; });
    return out;
}

bool is_results_name(const fs::path& p) { return p.extension() == ".h5"; }

}  // namespace

std::vector<fs::path> reuse_files(const std::vector<fs::path>& given) {
    std::vector<fs::path> out;
    std::set<fs::path> seen;
    auto add = [&](const fs::path& p) {
        std::error_code ec;
        const auto key = fs::weakly_canonical(p, ec);
        if (seen.insert(ec ? p : key).second) out.push_back(p);
    };
    for (const auto& path : given) {
        std::error_code ec;
        if (fs::is_directory(path, ec)) {
            std::vector<fs::path> members;
            for (const auto& entry : fs::directory_iterator(path)) {
                if (entry.is_regular_file() && is_results_name(entry.path())) members.push_back(entry.path());
            }
            std::sort(members.begin(), members.end());
            for (const auto& m : members) add(m);
        } else if (fs::exists(path, ec)) {
            add(path);
        } else {
            throw InputError("--reuse", path.string() + ": no such file or folder");
        }
    }
    return out;
}

ReuseReport reuse_runs(const StudyContext& context, const ReuseRequest& request, std::vector<bool>& done,
                       const std::function<void(RunRecord&&)>& sink) {
    ReuseReport report;
    std::set<fs::path> explicit_files;
    for (const auto& p : request.paths) {
        std::error_code ec;
        if (!fs::is_directory(p, ec)) explicit_files.insert(p);
    }
    std::vector<StoredRuns> sources;
    for (const auto& path : reuse_files(request.paths)) {
        sources.emplace_back(path, context.model, context.study.want_series, request.reuse_failed, explicit_files.count(path) > 0);
        report.sources.push_back({path, 0, sources.back().note()});
    }
    if (std::none_of(sources.begin(), sources.end(), [](const StoredRuns& s) { return s.usable(); })) return report;
    const run_inputs::Texts builder(context.study, context.model, context.plan);
    const unsigned threads = resolve_threads(request.threads);
    const Selection& selection = context.selection;
    for (std::uint64_t first = 0; first < selection.rows(); first += block_rows) {
        if (request.interrupt && request.interrupt->load()) {
            report.interrupted = true;
            break;
        }
        std::vector<std::uint64_t> run_ids, rows;
        for (std::uint64_t row = first; row < std::min(selection.rows(), first + block_rows); ++row) {
            if (done[row]) continue;
            rows.push_back(row);
            run_ids.push_back(selection.run_id(row));
        }
        if (rows.empty()) continue;
        const auto texts = builder.texts(run_ids, threads);
        auto matches = match_block(sources, run_ids, rows, texts);
        for (const auto& m : matches) {
            done[m.row] = true;
            ++report.sources[m.source].runs;
        }
        for (auto& record : copy_block(sources, std::move(matches), context.plan)) {
            ++report.reused;
            if (record.status == RunStatus::failed) ++report.failed;
            if (record.status == RunStatus::flagged) ++report.flagged;
            sink(std::move(record));
        }
    }
    return report;
}

std::string reuse_provenance(const std::vector<ReuseSource>& sources) {
    json list = json::array();
    for (const auto& s : sources) list.push_back({{"file", s.path.string()}, {"runs", s.runs}});
    return list.dump(-1, ' ', false, json::error_handler_t::replace);
}

void sum_reuse_provenance(json& merged, const std::vector<json>& part_provenances) {
    std::vector<ReuseSource> total;
    std::int64_t computed = 0, reused = 0;
    bool any = false;
    for (const auto& p : part_provenances) {
        if (!p.contains("reused_from") || !p["reused_from"].is_string()) continue;
        any = true;
        computed += p.value("computed", std::int64_t{0});
        reused += p.value("reused", std::int64_t{0});
        const json list = json::parse(p["reused_from"].get<std::string>(), nullptr, false);
        if (!list.is_array()) continue;
        for (const auto& s : list) {
            const fs::path file = s.value("file", std::string());
            const auto runs = s.value("runs", std::uint64_t{0});
            auto it = std::find_if(total.begin(), total.end(), [&](const ReuseSource& t) { return t.path == file; });
            if (it == total.end())
                total.push_back({file, runs, ""});
            else
                it->runs += runs;
        }
    }
    if (!any) return;
    merged["computed"] = computed;
    merged["reused"] = reused;
    merged["reused_from"] = reuse_provenance(total);
}

}  // namespace sweep
