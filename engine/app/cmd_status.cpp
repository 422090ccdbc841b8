// sweep status OUT.h5 [--format text|json]: a study sent to Slurm by sweep submit, shard by shard,
// with the line that resubmits what did not finish (submission_status.hpp says how each is told).
#include <iostream>

#include "cli.hpp"
#include "printable.hpp"
#include "submission_status.hpp"

namespace sweep::cli {
namespace {

std::string shards(std::size_t n) { return std::to_string(n) + (n == 1 ? " shard" : " shards"); }

// "3-5, 9": the shard numbers of a list of numbers or of {"shard", "detail"} entries.
std::string numbers(const json& entries) {
    std::string out;
    for (std::size_t i = 0; i < entries.size();) {
        auto at = [&](std::size_t j) {
            return entries[j].is_object() ? entries[j]["shard"].get<std::uint64_t>() : entries[j].get<std::uint64_t>();
        };
        std::size_t j = i;
        while (j + 1 < entries.size() && at(j + 1) == at(j) + 1) ++j;
        if (!out.empty()) out += ", ";
        out += std::to_string(at(i));
        if (j > i) out += "-" + std::to_string(at(j));
        i = j + 1;
    }
    return out;
}

// The shards of one state, with each one's reason (the first 8; then how many more).
void print_state(const char* label, const json& entries) {
    if (entries.empty()) return;
    std::cout << label << shards(entries.size()) << ": " << numbers(entries) << '\n';
    for (std::size_t i = 0; i < entries.size() && entries[i].is_object(); ++i) {
        if (i == 8) {
            std::cout << "  ... and " << shards(entries.size() - 8) << " more\n";
            break;
        }
        std::cout << "  shard " << entries[i]["shard"] << ": " << printable(entries[i]["detail"].get<std::string>()) << '\n';
    }
}

void print_text(const json& d) {
    if (d["merged"] == true) {
        const auto& r = d["runs"];
        std::cout << printable(d["file"].get<std::string>()) << ": merged, " << d["rows"] << (d["rows"] == 1 ? " run (" : " runs (")
                  << r["ok"] << " ok, " << r["flagged"] << " flagged, " << r["failed"] << " failed, " << r["not_run"] << " not run)\n";
        return;
    }
    std::cout << "submission " << d["run_count"] << " runs in " << shards(d["shards"].get<std::size_t>()) << " on " << d["tasks"]
              << " array tasks" << (d["array_job"].is_null() ? std::string() : ", array job " + d["array_job"].get<std::string>())
              << " (scripts in " << printable(d["scripts"].get<std::string>()) << ")\n";
    const auto& r = d["runs_done"];
    std::cout << "done       " << d["done"].size() << " of " << shards(d["shards"].get<std::size_t>())
              << (d["done"].empty() ? "" : ": " + numbers(d["done"])) << " (" << r["ok"] << " ok, " << r["flagged"] << " flagged, "
              << r["failed"] << " failed runs)\n";
    print_state("running    ", d["running"]);
    print_state("stopped    ", d["stopped"]);
    print_state("failed     ", d["failed"]);
    print_state("missing    ", d["missing"]);
    if (d["squeue"] != "asked") std::cout << "squeue     " << d["squeue"].get<std::string>() << '\n';
    // pasted into bash as printed: shell_quote'd, whatever bytes the folder's path holds
    if (!d["resubmit"].is_null()) {
        std::cout << "resubmit   " << d["resubmit"].get<std::string>() << "\nthen merge " << d["merge"].get<std::string>()
                  << " (ARRAY_JOB_ID: the id sbatch printed)\n";
    } else if (d["running"].empty()) {
        std::cout << "merge      " << d["merge"].get<std::string>() << " (unless the merge job submitted with the array runs already)\n";
    }
}

}  // namespace

void setup_status(CLI::App& app, Context&) {
    auto path = std::make_shared<std::string>();
    auto format = std::make_shared<std::string>("text");
    auto* cmd = app.add_subcommand("status", "how far a study sent by sweep submit has got, and the line that resubmits what is missing");
    cmd->add_option("results", *path, "the merged results file sweep submit was given (-o), or its scripts folder OUT.h5.slurm")
        ->required();
    cmd->add_option("--format", *format, "text or json")->check(CLI::IsMember({"text", "json"}));
    cmd->callback([path, format] {
        const json d = submission_status(*path);
        if (*format == "json")
            std::cout << d.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
        else
            print_text(d);
    });
}

}  // namespace sweep::cli
