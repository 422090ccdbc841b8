// sweep info OUT.h5 [--failures]
#include <algorithm>
#include <map>
#include <tuple>
#include <iostream>

#include "cli.hpp"
#include "parts_summary.hpp"
#include "printable.hpp"
#include "sweep/error.hpp"
#include "sweep/journal.hpp"
#include "sweep/results.hpp"

namespace sweep::cli {
namespace {

// A study still running or interrupted: what its journal holds.
void journal_info(const std::filesystem::path& folder) {
    const JournalSummary j = read_journal(folder);
    const auto& m = j.manifest;
    const auto rows = Selection{m.value("run_count", 0ull), m.value("shard_index", 0ull), m.value("shard_count", 1ull)}.rows();
    std::cout << "journal    " << folder.string() << " (partial: the final file is assembled when every run is done)\n";
    std::cout << "study      " << printable(m["study"].value("name", std::string())) << " (sha256 " << m.value("study_sha256", std::string()).substr(0, 16)
              << ")\n";
    std::cout << "model      " << m.value("model", std::string()) << " " << m.value("model_version", std::string()) << '\n';
    std::cout << "runs       " << j.durable << " of " << rows << " done (" << j.failed << " failed) in " << j.batches << " batches, "
              << j.sessions << " sessions; continue with sweep run STUDY --resume\n";
}

// "3-8, 12, 40-44": consecutive run ids as ranges, at most `shown` ranges then "...".
std::string id_ranges(const std::vector<std::int64_t>& ids, std::size_t shown = 8) {
    std::string out;
    std::size_t ranges = 0;
    for (std::size_t i = 0; i < ids.size();) {
        std::size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1) ++j;
        if (ranges++ == shown) return out + ", ...";
        out += (out.empty() ? "" : ", ") + std::to_string(ids[i]) + (j > i ? "-" + std::to_string(ids[j]) : "");
        i = j + 1;
    }
    return out;
}

// Failed and flagged runs grouped by identical reason, the largest groups first.
void print_reasons(const ResultsTable& table, std::uint64_t failed, std::uint64_t flagged) {
    struct Group {
        int status;
        std::string code, message;
        std::vector<std::int64_t> ids;
    };
    std::map<std::tuple<int, std::string, std::string>, std::size_t> index;
    std::vector<Group> groups;
    for (std::size_t r = 0; r < table.run_id.size(); ++r) {
        const int status = table.status[r];
        if (status != static_cast<int>(RunStatus::failed) && status != static_cast<int>(RunStatus::flagged)) continue;
        const auto key = std::make_tuple(status, table.failure_code[r], table.failure_message[r]);
        auto [it, added] = index.try_emplace(key, groups.size());
        if (added) groups.push_back({status, table.failure_code[r], table.failure_message[r], {}});
        groups[it->second].ids.push_back(table.run_id[r]);
    }
    std::stable_sort(groups.begin(), groups.end(), [](const Group& a, const Group& b) {
        return a.status != b.status ? a.status < b.status : a.ids.size() > b.ids.size();
    });
    std::cout << "failures (" << failed << " failed, " << flagged << " flagged; " << groups.size() << " distinct reasons)\n";
    for (auto& g : groups) {
        std::sort(g.ids.begin(), g.ids.end());
        std::cout << "  " << to_string(static_cast<RunStatus>(g.status)) << " " << g.ids.size() << (g.ids.size() == 1 ? " run" : " runs")
                  << " (run " << id_ranges(g.ids) << ") " << printable(g.code) << ": " << printable(g.message) << '\n';
    }
}

// "3 computed, 12 reused from old.h5" (sweep run --reuse: /provenance computed and reused_from).
std::string reuse_line(const json& provenance) {
    std::string text = std::to_string(provenance.value("computed", std::int64_t{0})) + " computed";
    const json sources = json::parse(provenance["reused_from"].get<std::string>(), nullptr, false);
    if (!sources.is_array()) return text + ", reused from an unreadable list";
    for (const auto& src : sources) {
        text += ", " + std::to_string(src.value("runs", std::int64_t{0})) + " reused from " + printable(src.value("file", std::string()));
    }
    return text;
}

void info(const std::string& path, bool failures) {
    const std::filesystem::path journal = Journal::folder_for(path);
    if (std::filesystem::is_directory(path)) return journal_info(path);
    if (!std::filesystem::exists(path) && std::filesystem::is_directory(journal)) return journal_info(journal);
    const ResultsSummary s = read_summary(path);
    const std::string name = s.study.value("name", std::string());
    std::cout << "study      " << printable(name) << " (sha256 " << s.study_sha256.substr(0, 16) << ")\n";
    std::cout << "model      " << s.model << " " << s.model_version << '\n';
    std::cout << "runs       " << s.rows << " in this file of " << s.run_count << " in the study: " << s.ok << " ok, " << s.flagged
              << " flagged, " << s.failed << " failed, " << s.not_run << " not run\n";
    const auto& p = s.provenance;
    if (p.contains("reused_from")) std::cout << "reuse      " << reuse_line(p) << '\n';
    auto attr = [&](const char* key) { return p.contains(key) ? (p[key].is_string() ? p[key].get<std::string>() : p[key].dump()) : std::string("?"); };
    if (s.parts.empty()) {
        std::cout << "provenance " << attr("user") << "@" << attr("host") << ", " << attr("started_utc") << " .. " << attr("finished_utc")
                  << ", " << attr("wall_s") << " s on " << attr("threads") << " threads, shard " << attr("shard") << '\n';
    } else {  // a merged file: the runs were computed by its parts
        std::cout << "provenance merged by " << attr("user") << "@" << attr("host") << " at " << attr("started_utc") << '\n';
        std::cout << "parts      " << parts_summary(s.parts) << '\n';
    }
    std::cout << "build      sweep " << attr("sweep_version") << " commit " << attr("git_commit")
              << (attr("git_dirty") == "1" ? " (dirty)" : "") << ", " << attr("compiler") << " " << attr("build_type") << '\n';
    std::cout << "command    " << printable(attr("command_line")) << '\n';

    if (const auto slowest = slowest_runs(path, 5); !slowest.empty()) {
        std::cout << "slowest   ";
        for (const auto& [id, wall] : slowest) std::cout << " run " << id << " " << wall << " s;";
        std::cout << '\n';
    }
    std::cout << "columns (" << s.columns.size() << ")\n";
    for (const auto& c : s.columns) {
        std::cout << "  " << printable(c.name) << " [" << printable(c.units) << "] " << c.role << ": " << printable(c.description) << '\n';
    }
    if (failures) print_reasons(read_table(path), s.failed, s.flagged);  // the user asked: the whole table
}

}  // namespace

void setup_info(CLI::App& app, Context&) {
    auto path = std::make_shared<std::string>();
    auto failures = std::make_shared<bool>(false);
    auto* cmd = app.add_subcommand("info", "summarise a results file: study, run counts, columns, provenance");
    cmd->add_option("results", *path, "results file (HDF5)")->required();
    cmd->add_flag("--failures", *failures, "list the failed runs with their messages");
    cmd->callback([path, failures] { info(*path, *failures); });
}

}  // namespace sweep::cli
