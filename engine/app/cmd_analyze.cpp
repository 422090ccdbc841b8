// sweep analyze sobol|morris OUT.h5 --output NAME [--output ...] [--bootstrap B] [--seed S]
//   [--confidence C] [--failed drop|refuse] [--format table|json|csv] [--no-write]
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "printable.hpp"
#include "sweep/analysis.hpp"

namespace sweep::cli {
namespace {

struct Args {
    std::string method, results, format = "table", failed = "drop";
    std::vector<std::string> outputs;
    std::size_t bootstrap = 500;
    std::uint64_t seed = 0;
    double confidence = 0.95;
    bool no_write = false;
};

std::string fixed4(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4f", v);
    return b;
}

json interval_json(const Interval& i) { return {{"estimate", i.estimate}, {"low", i.low}, {"high", i.high}}; }

json output_json(const AnalysisReport& r, const OutputAnalysis& o) {
    json inputs = json::array();
    for (std::size_t i = 0; i < r.inputs.size(); ++i) {
        json row = {{"input", r.inputs[i]}};
        if (r.method == "sobol") {
            row["S1"] = interval_json(o.sobol.first[i]);
            row["ST"] = interval_json(o.sobol.total[i]);
            if (r.second_order) {
                json s2 = json::object();
                for (std::size_t j = i + 1; j < r.inputs.size(); ++j) s2[r.inputs[j]] = interval_json(o.sobol.second[i][j]);
                row["S2"] = s2;
            }
        } else {
            row["mu"] = interval_json(o.morris.mu[i]);
            row["mu_star"] = interval_json(o.morris.mu_star[i]);
            row["sigma"] = o.morris.sigma[i];
        }
        inputs.push_back(row);
    }
    return {{"output", o.output},
            {"sample_size", o.blocks_used},
            {"blocks_dropped",
             {{"failed", o.dropped.failed},
              {"flagged", o.dropped.flagged},
              {"not_run", o.dropped.not_run},
              {"non_finite", o.dropped.non_finite}}},
            {"inputs", inputs}};
}

void print_table(const AnalysisReport& r, const OutputAnalysis& o) {
    const int pct = static_cast<int>(r.bootstrap.confidence * 100.0 + 0.5);
    std::cout << r.method << " indices of " << o.output << ": " << o.blocks_used << " of " << r.blocks << " blocks ("
              << o.blocks_used * r.runs_per_block << " runs), " << o.dropped.total() << " dropped";
    if (o.dropped.total()) {
        std::cout << " (" << o.dropped.failed << " failed, " << o.dropped.flagged << " flagged, " << o.dropped.not_run << " not run, "
                  << o.dropped.non_finite << " non-finite)";
    }
    std::cout << "; " << pct << " % intervals from " << r.bootstrap.replicates << " bootstrap replicates\n";
    const auto cell = [](const Interval& i) { return fixed4(i.estimate) + " [" + fixed4(i.low) + ", " + fixed4(i.high) + "]"; };
    int width = 5;
    for (const auto& name : r.inputs) width = std::max(width, static_cast<int>(printable(name).size()));
    if (r.method == "sobol") {
        std::printf("  %-*s  %-26s %s\n", width, "input", "S1", "ST");
        for (std::size_t i = 0; i < r.inputs.size(); ++i) {
            std::printf("  %-*s  %-26s %s\n", width, printable(r.inputs[i]).c_str(), cell(o.sobol.first[i]).c_str(),
                        cell(o.sobol.total[i]).c_str());
        }
        for (std::size_t i = 0; r.second_order && i < r.inputs.size(); ++i) {
            for (std::size_t j = i + 1; j < r.inputs.size(); ++j) {
                std::printf("  S2 %s, %s: %s\n", printable(r.inputs[i]).c_str(), printable(r.inputs[j]).c_str(),
                            cell(o.sobol.second[i][j]).c_str());
            }
        }
    } else {
        std::printf("  %-*s  %-26s %-26s %s\n", width, "input", "mu*", "mu", "sigma");
        for (std::size_t i = 0; i < r.inputs.size(); ++i) {
            std::printf("  %-*s  %-26s %-26s %.4g\n", width, printable(r.inputs[i]).c_str(), cell(o.morris.mu_star[i]).c_str(),
                        cell(o.morris.mu[i]).c_str(), o.morris.sigma[i]);
        }
    }
}

void print_csv(const AnalysisReport& r) {
    const bool sobol = r.method == "sobol";
    std::cout << (sobol ? "output,input,S1,S1_low,S1_high,ST,ST_low,ST_high\n"
                        : "output,input,mu_star,mu_star_low,mu_star_high,mu,mu_low,mu_high,sigma\n");
    const auto g = [](double v) {
        char b[32];
        std::snprintf(b, sizeof b, "%.17g", v);
        return std::string(b);
    };
    const auto three = [&](const Interval& i) { return g(i.estimate) + "," + g(i.low) + "," + g(i.high); };
    for (const auto& o : r.outputs) {
        for (std::size_t i = 0; i < r.inputs.size(); ++i) {
            std::cout << o.output << "," << r.inputs[i] << ","
                      << (sobol ? three(o.sobol.first[i]) + "," + three(o.sobol.total[i])
                                : three(o.morris.mu_star[i]) + "," + three(o.morris.mu[i]) + "," + g(o.morris.sigma[i]))
                      << '\n';
        }
    }
}

void analyze(const Args& a) {
    AnalysisRequest request{a.results,
                            a.method,
                            a.outputs,
                            {a.bootstrap, a.seed, a.confidence},
                            a.failed == "refuse" ? FailedBlocks::refuse : FailedBlocks::drop};
    const AnalysisReport report = run_analysis(request, !a.no_write);
    if (a.format == "csv") return print_csv(report);
    if (a.format == "json") {
        json outputs = json::array();
        for (const auto& o : report.outputs) outputs.push_back(output_json(report, o));
        std::cout << json{{"method", report.method},
                          {"estimator", report.estimator},
                          {"design_axis", report.design_pointer},
                          {"blocks", report.blocks},
                          {"runs_per_block", report.runs_per_block},
                          {"bootstrap",
                           {{"replicates", report.bootstrap.replicates},
                            {"seed", report.bootstrap.seed},
                            {"confidence", report.bootstrap.confidence}}},
                          {"outputs", outputs}}
                         .dump(2)
                  << '\n';
        return;
    }
    for (const auto& o : report.outputs) print_table(report, o);
    if (!a.no_write) std::cout << "written to " << printable(a.results) << ": /analysis/" << report.method << "/<output>\n";
}

}  // namespace

void setup_analyze(CLI::App& app, Context&) {
    auto args = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("analyze", "Sobol' indices or Morris effects of a saltelli or morris study's results");
    cmd->add_option("method", args->method, "sobol or morris")->required()->check(CLI::IsMember({"sobol", "morris"}));
    cmd->add_option("results", args->results, "results file (OUT.h5)")->required();
    cmd->add_option("--output", args->outputs, "output column to analyze (repeat for several)")->required();
    cmd->add_option("--bootstrap", args->bootstrap, "bootstrap replicates for the intervals (0: none)")->check(CLI::Range(0, 100000));
    cmd->add_option("--seed", args->seed, "seed of the bootstrap weights");
    cmd->add_option("--confidence", args->confidence, "confidence level of the intervals")->check(CLI::Range(0.5, 0.999));
    cmd->add_option("--failed", args->failed, "drop (leave out every block with a run not clean) or refuse")
        ->check(CLI::IsMember({"drop", "refuse"}));
    cmd->add_option("--format", args->format, "table, json or csv")->check(CLI::IsMember({"table", "json", "csv"}));
    cmd->add_flag("--no-write", args->no_write, "do not write /analysis into the results file");
    cmd->callback([args] { analyze(*args); });
}

}  // namespace sweep::cli
