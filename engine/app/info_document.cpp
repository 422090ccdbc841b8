#include "info_document.hpp"

#include <algorithm>
#include <map>
#include <tuple>

#include "parts_summary.hpp"
#include "sweep/journal.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// Failed and flagged runs grouped by identical reason, the largest groups first.
json failure_groups(const ResultsTable& table) {
    std::map<std::tuple<int, std::string, std::string>, std::vector<std::int64_t>> groups;
    for (std::size_t r = 0; r < table.run_id.size(); ++r) {
        const int status = table.status[r];
        if (status != static_cast<int>(RunStatus::failed) && status != static_cast<int>(RunStatus::flagged)) continue;
        groups[{status, table.failure_code[r], table.failure_message[r]}].push_back(table.run_id[r]);
    }
    std::vector<std::pair<std::tuple<int, std::string, std::string>, std::vector<std::int64_t>>> sorted(groups.begin(), groups.end());
    std::stable_sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
        const int sa = std::get<0>(a.first), sb = std::get<0>(b.first);
        return sa != sb ? sa < sb : a.second.size() > b.second.size();
    });
    json out = json::array();
    for (auto& [key, ids] : sorted) {
        std::sort(ids.begin(), ids.end());
        out.push_back({{"status", std::string(to_string(static_cast<RunStatus>(std::get<0>(key))))},
                       {"code", std::get<1>(key)},
                       {"message", std::get<2>(key)},
                       {"runs", ids.size()},
                       {"run_ids", ids}});
    }
    return out;
}

// /provenance computed and reused_from (sweep run --reuse), or null.
json reuse_of(const json& provenance) {
    if (!provenance.contains("reused_from")) return nullptr;
    json sources = json::parse(provenance["reused_from"].get<std::string>(), nullptr, false);
    json from = json::array();
    if (sources.is_array()) {
        for (const auto& src : sources)
            from.push_back({{"file", src.value("file", std::string())}, {"runs", src.value("runs", std::int64_t{0})}});
    }
    return {{"computed", provenance.value("computed", std::int64_t{0})}, {"reused_from", sources.is_array() ? from : json(nullptr)}};
}

json value_or_null(const json& object, const char* key) { return object.contains(key) ? object[key] : json(nullptr); }

json provenance_of(const json& p) {
    json out = json::object();
    for (const char* key : {"user", "host", "started_utc", "finished_utc", "wall_s", "threads", "shard"}) out[key] = value_or_null(p, key);
    return out;
}

json build_of(const json& p) {
    json out = json::object();
    for (const char* key : {"sweep_version", "git_commit", "compiler", "build_type"}) out[key] = value_or_null(p, key);
    out["git_dirty"] = p.contains("git_dirty") ? json(p["git_dirty"] == 1 || p["git_dirty"] == "1") : json(nullptr);
    return out;
}

}  // namespace

json identity(const fs::path& file, const std::string& study, const std::string& sha256, const std::string& model,
              const std::string& version, std::uint64_t run_count, std::uint64_t rows) {
    return {{"file", file.string()},  {"study", study}, {"study_sha256", sha256}, {"model", model}, {"model_version", version},
            {"run_count", run_count}, {"rows", rows}};
}

json columns_json(const std::vector<ColumnInfo>& columns) {
    json out = json::array();
    for (const auto& c : columns) {
        // the swept parameters, the model's outputs, and the engine's own columns (ids, status, timing)
        const std::string role = c.role == "parameter" || c.role == "output" ? c.role : "engine";
        out.push_back(
            {{"name", c.name}, {"unit", c.units}, {"type", c.type}, {"role", role}, {"hdf5_role", c.role}, {"description", c.description}});
    }
    return out;
}

json results_document(const fs::path& path, bool failures) {
    const ResultsSummary s = read_summary(path);
    json slowest = json::array();
    for (const auto& [id, wall] : slowest_runs(path, 5)) slowest.push_back({{"run_id", id}, {"wall_s", wall}});
    const json& p = s.provenance;
    json d = identity(path, s.study.value("name", std::string()), s.study_sha256, s.model, s.model_version, s.run_count, s.rows);
    d["complete"] = true;
    d["runs"] = {{"ok", s.ok}, {"flagged", s.flagged}, {"failed", s.failed}, {"not_run", s.not_run}};
    d.update(json{{"reuse", reuse_of(p)},
                  {"provenance", provenance_of(p)},
                  {"merged_parts", s.parts.empty() ? json(nullptr) : parts_totals(s.parts)},
                  {"build", build_of(p)},
                  {"command_line", value_or_null(p, "command_line")},
                  {"slowest_runs", slowest},
                  {"columns", columns_json(s.columns)},
                  {"failures", failures ? failure_groups(read_table(path)) : json(nullptr)}});
    return d;
}

json journal_document(const fs::path& folder) {
    const JournalSummary j = read_journal(folder);
    const auto& m = j.manifest;
    const auto rows = Selection{m.value("run_count", 0ull), m.value("shard_index", 0ull), m.value("shard_count", 1ull)}.rows();
    json d = identity(folder, m.value("study", json::object()).value("name", std::string()), m.value("study_sha256", std::string()),
                      m.value("model", std::string()), m.value("model_version", std::string()), m.value("run_count", 0ull), rows);
    d["complete"] = false;
    d["runs"] = {{"done", j.durable}, {"failed", j.failed}};
    d.update(json{{"batches", j.batches}, {"sessions", j.sessions}});
    return d;
}

}  // namespace sweep::cli
