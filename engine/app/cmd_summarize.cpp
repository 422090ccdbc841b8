// sweep summarize OUT.h5 --by PARAM[,PARAM] --of OUTPUT[,OUTPUT] [--stat min,max,...]
//   [--format table|csv|json] [--include-flagged]
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "printable.hpp"
#include "sweep/summary.hpp"

#include <cmath>

namespace sweep::cli {
namespace {

struct Args {
    std::string results, format = "table";
    std::vector<std::string> by, of, stats = {"count", "min", "max", "mean", "std", "p05", "p50", "p95"};
    bool include_flagged = false;
};

std::string number(double v, const char* format) {
    if (std::isnan(v)) return "nan";
    char b[40];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

std::string key_text(const json& v) { return v.is_string() ? v.get<std::string>() : number(v.get<double>(), "%.10g"); }

void print_csv(const SummaryReport& r) {
    std::string header;
    for (const auto& b : r.by) header += b + ",";
    std::cout << header << "output";
    for (const auto& s : r.stats) std::cout << "," << s;
    std::cout << '\n';
    for (const auto& g : r.groups) {
        for (std::size_t o = 0; o < r.of.size(); ++o) {
            for (const auto& k : g.key) std::cout << (k.is_string() ? json(k).dump() : key_text(k)) << ",";
            std::cout << r.of[o];
            for (double v : g.values[o]) std::cout << "," << number(v, "%.17g");
            std::cout << '\n';
        }
    }
}

void print_json(const SummaryReport& r) {
    json groups = json::array();
    for (const auto& g : r.groups) {
        json key = json::object(), outputs = json::object();
        for (std::size_t b = 0; b < r.by.size(); ++b) key[r.by[b]] = g.key[b];
        for (std::size_t o = 0; o < r.of.size(); ++o) {
            json stats = json::object();
            for (std::size_t s = 0; s < r.stats.size(); ++s)
                stats[r.stats[s]] = std::isnan(g.values[o][s]) ? json(nullptr) : json(g.values[o][s]);
            outputs[r.of[o]] = stats;
        }
        groups.push_back({{"key", key}, {"outputs", outputs}});
    }
    std::cout << json{{"by", r.by},
                      {"of", r.of},
                      {"stats", r.stats},
                      {"rows", r.rows},
                      {"rows_used", r.rows_used},
                      {"approximate", r.approximate},
                      {"groups", groups}}
                     .dump(2)
              << '\n';
}

void print_table(const SummaryReport& r) {
    std::cout << r.rows_used << " of " << r.rows << " runs used, " << r.groups.size() << " groups"
              << (r.approximate ? "; some percentiles interpolated inside a crowded bin" : "") << '\n';
    for (const auto& b : r.by) std::printf("%-16s ", printable(b).c_str());
    std::printf("%-28s", "output");
    for (const auto& s : r.stats) std::printf(" %12s", printable(s).c_str());
    std::printf("\n");
    for (const auto& g : r.groups) {
        for (std::size_t o = 0; o < r.of.size(); ++o) {
            for (const auto& k : g.key) std::printf("%-16s ", printable(key_text(k)).c_str());
            std::printf("%-28s", printable(r.of[o]).c_str());
            for (double v : g.values[o]) std::printf(" %12s", number(v, "%.6g").c_str());
            std::printf("\n");
        }
    }
}

}  // namespace

void setup_summarize(CLI::App& app, Context&) {
    auto args = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("summarize", "statistics of outputs grouped by parameters, streamed over a results file");
    cmd->add_option("results", args->results, "results file (OUT.h5)")->required();
    cmd->add_option("--by", args->by, "columns to group by (comma-separated)")->delimiter(',');
    cmd->add_option("--of", args->of, "output columns to summarize (comma-separated)")->required()->delimiter(',');
    cmd->add_option("--stat", args->stats, "count,min,max,mean,std,pNN (default: all with p05,p50,p95)")->delimiter(',');
    cmd->add_option("--format", args->format, "table, csv or json")->check(CLI::IsMember({"table", "csv", "json"}));
    cmd->add_flag("--include-flagged", args->include_flagged, "count flagged runs with the clean ones");
    cmd->callback([args] {
        const auto report = summarize_results({args->results, args->by, args->of, args->stats, args->include_flagged});
        if (args->format == "csv")
            print_csv(report);
        else if (args->format == "json")
            print_json(report);
        else
            print_table(report);
    });
}

}  // namespace sweep::cli
