// sweep info OUT.h5 [--failures] [--format text|json]
#include <iostream>

#include "cli.hpp"
#include "durations.hpp"
#include "info_document.hpp"
#include "parts_summary.hpp"
#include "printable.hpp"
#include "sweep/journal.hpp"

namespace sweep::cli {
namespace {

std::string text(const json& value) {
    if (value.is_null()) return "?";
    return value.is_string() ? value.get<std::string>() : value.dump();
}

std::string count(std::uint64_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); }

std::string seconds(const json& value) { return value.is_number() ? human_duration(value.get<double>()) : "? s"; }

void print_journal(const json& d) {
    const auto& runs = d["runs"];
    std::cout << "journal    " << printable(d["file"].get<std::string>())
              << " (partial: the final file is assembled when every run is done)\n";
    std::cout << "study      " << printable(d["study"].get<std::string>()) << " (sha256 "
              << d["study_sha256"].get<std::string>().substr(0, 16) << ")\n";
    std::cout << "model      " << text(d["model"]) << " " << text(d["model_version"]) << '\n';
    std::cout << "runs       " << runs["done"].get<std::uint64_t>() << " of " << d["rows"].get<std::uint64_t>() << " done ("
              << runs["failed"].get<std::uint64_t>() << " failed) in " << count(d["batches"].get<std::uint64_t>(), "batch", "batches")
              << ", " << count(d["sessions"].get<std::uint64_t>(), "session", "sessions") << "; continue with sweep run STUDY --resume\n";
}

// "3-8, 12, 40-44": consecutive run ids as ranges, at most `shown` ranges then "...".
std::string id_ranges(const json& ids, std::size_t shown = 8) {
    std::string out;
    std::size_t ranges = 0;
    for (std::size_t i = 0; i < ids.size();) {
        std::size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1].get<std::int64_t>() == ids[j].get<std::int64_t>() + 1) ++j;
        if (ranges++ == shown) return out + ", ...";
        if (!out.empty()) out += ", ";
        out += ids[i].dump();
        if (j > i) out += "-" + ids[j].dump();
        i = j + 1;
    }
    return out;
}

void print_failures(const json& d) {
    const auto& runs = d["runs"];
    std::cout << "failures (" << runs["failed"].get<std::uint64_t>() << " failed, " << runs["flagged"].get<std::uint64_t>() << " flagged; "
              << count(d["failures"].size(), "distinct reason", "distinct reasons") << ")\n";
    for (const auto& g : d["failures"]) {
        std::cout << "  " << g["status"].get<std::string>() << " " << count(g["runs"].get<std::uint64_t>(), "run", "runs") << " (run "
                  << id_ranges(g["run_ids"]) << ") " << printable(g["code"].get<std::string>()) << ": "
                  << printable(g["message"].get<std::string>()) << '\n';
    }
}

void print_provenance(const json& d) {
    const auto& p = d["provenance"];
    if (d["merged_parts"].is_null()) {
        const auto threads = p["threads"].is_number() ? p["threads"].get<std::uint64_t>() : 0;
        std::cout << "provenance " << text(p["user"]) << "@" << text(p["host"]) << ", " << text(p["started_utc"]) << " .. "
                  << text(p["finished_utc"]) << ", " << seconds(p["wall_s"]) << " on "
                  << (p["threads"].is_number() ? count(threads, "thread", "threads") : "? threads") << ", shard " << text(p["shard"])
                  << '\n';
    } else {  // a merged file: the runs were computed by its parts
        std::cout << "provenance merged by " << text(p["user"]) << "@" << text(p["host"]) << " at " << text(p["started_utc"]) << '\n';
        std::cout << "parts      " << parts_text(d["merged_parts"]) << '\n';
    }
    const auto& b = d["build"];
    std::cout << "build      sweep " << text(b["sweep_version"]) << " commit " << text(b["git_commit"])
              << (b["git_dirty"] == true ? " (dirty)" : "") << ", " << text(b["compiler"]) << " " << text(b["build_type"]) << '\n';
    std::cout << "command    " << printable(text(d["command_line"])) << '\n';
}

void print_results(const json& d) {
    const auto& runs = d["runs"];
    std::cout << "study      " << printable(d["study"].get<std::string>()) << " (sha256 "
              << d["study_sha256"].get<std::string>().substr(0, 16) << ")\n";
    std::cout << "model      " << text(d["model"]) << " " << text(d["model_version"]) << '\n';
    std::cout << "runs       " << d["rows"].get<std::uint64_t>() << " in this file of " << d["run_count"].get<std::uint64_t>()
              << " in the study: " << runs["ok"] << " ok, " << runs["flagged"] << " flagged, " << runs["failed"] << " failed, "
              << runs["not_run"] << " not run\n";
    if (const auto& r = d["reuse"]; !r.is_null()) {
        std::cout << "reuse      " << r["computed"] << " computed";
        if (!r["reused_from"].is_array()) std::cout << ", reused from an unreadable list";
        for (const auto& src : r["reused_from"])
            std::cout << ", " << src["runs"] << " reused from " << printable(src["file"].get<std::string>());
        std::cout << '\n';
    }
    print_provenance(d);
    if (!d["slowest_runs"].empty()) {
        std::cout << "slowest   ";
        for (const auto& s : d["slowest_runs"]) std::cout << " run " << s["run_id"] << " " << seconds(s["wall_s"]) << ";";
        std::cout << '\n';
    }
    std::cout << "columns (" << d["columns"].size() << ")\n";
    for (const auto& c : d["columns"]) {
        std::cout << "  " << printable(c["name"].get<std::string>()) << " [" << printable(c["unit"].get<std::string>()) << "] "
                  << c["role"].get<std::string>() << ": " << printable(c["description"].get<std::string>()) << '\n';
    }
    if (!d["failures"].is_null()) print_failures(d);
}

void info(const std::string& path, bool failures, const std::string& format) {
    const std::filesystem::path journal = Journal::folder_for(path);
    const bool unfinished =
        std::filesystem::is_directory(path) || (!std::filesystem::exists(path) && std::filesystem::is_directory(journal));
    const json d = unfinished ? journal_document(std::filesystem::is_directory(path) ? std::filesystem::path(path) : journal)
                              : results_document(path, failures);
    if (format == "json") {
        std::cout << d.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
        return;
    }
    if (unfinished)
        print_journal(d);
    else
        print_results(d);
}

}  // namespace

void setup_info(CLI::App& app, Context&) {
    auto path = std::make_shared<std::string>();
    auto failures = std::make_shared<bool>(false);
    auto format = std::make_shared<std::string>("text");
    auto* cmd = app.add_subcommand("info", "summarise a results file: study, run counts, columns, provenance");
    cmd->add_option("results", *path, "results file (HDF5), or an unfinished study's output or journal folder")->required();
    cmd->add_flag("--failures", *failures, "list the failed runs with their messages");
    cmd->add_option("--format", *format, "text or json (one document, the keys listed in the README)")
        ->check(CLI::IsMember({"text", "json"}));
    cmd->callback([path, failures, format] { info(*path, *failures, *format); });
}

}  // namespace sweep::cli
