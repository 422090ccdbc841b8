#include "sweep/analysis.hpp"

#include <cmath>

#include "design_json.hpp"
#include "runs_reader.hpp"
#include "sweep/error.hpp"

namespace sweep {
namespace {

constexpr std::uint64_t target_chunk_rows = 1 << 16;  // rows read at a time, rounded to whole blocks

const char* sobol_estimator =
    "S1: Saltelli et al. (2010) on mean-centred outputs; ST: Jansen (1999); S2: Saltelli (2002); V from f(A) and f(B)";
const char* morris_estimator = "Morris (1991) elementary effects in unit-cube coordinates; mu, mu* = mean |EE|, sigma (n - 1)";

DesignSpec design_of(const RunsReader& file, const std::string& method) {
    std::optional<DesignSpec> spec;
    try {
        spec = find_design(file.study());
    } catch (const InputError& e) {
        throw OutputError(file.path().string() + ": /study/json: " + e.pointer() + ": " + e.message());
    }
    const auto wanted = method == "sobol" ? AxisDesign::Method::saltelli : AxisDesign::Method::morris;
    const char* axis_kind = method == "sobol" ? "saltelli" : "morris";
    if (!spec || spec->design.method != wanted) {
        throw FileInputError(file.path().string(), "",
                             "the study has no " + std::string(axis_kind) + " axis (sweep analyze " + method + " reads the runs of a {\"" +
                                 axis_kind + "\": ...} axis)");
    }
    const std::uint64_t design_runs = spec->design.blocks * spec->design.runs_per_block();
    if (file.run_count() != design_runs) {
        throw FileInputError(file.path().string(), "",
                             "the study has " + std::to_string(file.run_count()) + " runs, its " + axis_kind + " axis " +
                                 std::to_string(design_runs) + " (expected the design to be the only axis with more than one value)");
    }
    if (file.shard_count() != 1 || file.rows() != file.run_count()) {
        throw FileInputError(file.path().string(), "",
                             "holds " + std::to_string(file.rows()) + " of the study's " + std::to_string(file.run_count()) +
                                 " runs (one shard: sweep merge the shards first)");
    }
    return *spec;
}

// Why a block cannot be used, if it cannot: its worst run status, else a non-finite value.
bool usable(const std::int8_t* status, const double* f, std::size_t n, DroppedBlocks& dropped) {
    for (std::size_t k = 0; k < n; ++k) {
        if (status[k] == 1) return ++dropped.failed, false;
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (status[k] == 2) return ++dropped.not_run, false;
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (status[k] == 3) return ++dropped.flagged, false;
    }
    for (std::size_t k = 0; k < n; ++k) {
        if (!std::isfinite(f[k])) return ++dropped.non_finite, false;
    }
    return true;
}

struct Estimators {
    std::vector<SobolEstimator> sobol;
    std::vector<MorrisEstimator> morris;
};

void stream_blocks(const RunsReader& file, const DesignSpec& spec, const AnalysisRequest& request, AnalysisReport& report,
                   Estimators& est) {
    const std::size_t per_block = spec.design.runs_per_block();
    const std::size_t d = spec.design.dimensions();
    const std::uint64_t chunk_blocks = std::max<std::uint64_t>(1, target_chunk_rows / per_block);
    std::vector<std::int8_t> status;
    std::vector<std::vector<double>> values(request.outputs.size());
    std::vector<std::size_t> moved(d);
    std::vector<int> direction(d);
    for (std::uint64_t first = 0; first < spec.design.blocks; first += chunk_blocks) {
        const std::uint64_t blocks = std::min(chunk_blocks, spec.design.blocks - first);
        file.status(first * per_block, blocks * per_block, status);
        for (std::size_t o = 0; o < request.outputs.size(); ++o)
            file.numbers(request.outputs[o], first * per_block, blocks * per_block, values[o]);
        for (std::uint64_t b = 0; b < blocks; ++b) {
            const std::uint64_t block = first + b;
            if (spec.design.method == AxisDesign::Method::morris) {
                const auto steps = morris_steps(spec.settings, d, block);
                for (std::size_t s = 0; s < d; ++s) moved[s] = steps[s].input, direction[s] = steps[s].direction;
            }
            for (std::size_t o = 0; o < request.outputs.size(); ++o) {
                const double* f = values[o].data() + b * per_block;
                if (!usable(status.data() + b * per_block, f, per_block, report.outputs[o].dropped)) continue;
                ++report.outputs[o].blocks_used;
                if (spec.design.method == AxisDesign::Method::saltelli)
                    est.sobol[o].add(f, block);
                else
                    est.morris[o].add(f, moved.data(), direction.data(), block);
            }
        }
    }
}

std::string dropped_text(const DroppedBlocks& d) {
    std::string s;
    const auto part = [&](std::uint64_t n, const char* what) {
        if (n) s += (s.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    };
    part(d.failed, "with a failed run");
    part(d.not_run, "with a run not run");
    part(d.flagged, "with a flagged run");
    part(d.non_finite, "with a non-finite value");
    return s;
}

}  // namespace

AnalysisReport analyze_results(const AnalysisRequest& request) {
    const RunsReader file(request.results);
    const DesignSpec spec = design_of(file, request.method);
    for (const auto& output : request.outputs) file.require_numeric(output, "--output", "output");
    AnalysisReport report;
    report.method = request.method;
    report.estimator = request.method == "sobol" ? sobol_estimator : morris_estimator;
    report.design_pointer = "/axes/" + std::to_string(spec.axis);
    report.inputs = spec.design.params;
    report.blocks = spec.design.blocks;
    report.runs_per_block = spec.design.runs_per_block();
    report.second_order = spec.design.second_order;
    report.levels = spec.design.levels;
    report.delta = spec.design.method == AxisDesign::Method::morris ? spec.design.delta() : 0.0;
    report.bootstrap = request.bootstrap;
    Estimators est;
    for (const auto& output : request.outputs) {
        report.outputs.push_back({output, {}, {}, {}, 0});
        if (request.method == "sobol")
            est.sobol.emplace_back(spec.design.dimensions(), spec.design.second_order, request.bootstrap);
        else
            est.morris.emplace_back(spec.design.dimensions(), spec.design.delta(), request.bootstrap);
    }
    stream_blocks(file, spec, request, report, est);
    for (std::size_t o = 0; o < report.outputs.size(); ++o) {
        auto& out = report.outputs[o];
        const std::string why = dropped_text(out.dropped);
        if (out.dropped.total() && request.failed == FailedBlocks::refuse) {
            throw FileInputError(request.results.string(), "",
                                 out.output + ": " + std::to_string(out.dropped.total()) + " of " + std::to_string(report.blocks) +
                                     " blocks are not usable (" + why + "); pass --failed drop to leave them out");
        }
        if (out.blocks_used < 2) {
            throw FileInputError(request.results.string(), "",
                                 out.output + ": " + std::to_string(out.blocks_used) + " of " + std::to_string(report.blocks) +
                                     " blocks usable" + (why.empty() ? "" : " (" + why + ")") + "; expected at least 2");
        }
        if (request.method == "sobol")
            out.sobol = est.sobol[o].result();
        else
            out.morris = est.morris[o].result();
    }
    return report;
}

}  // namespace sweep
