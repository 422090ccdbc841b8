// sweep plan STUDY.json [--limit N] [--format table|csv|json]  and  sweep validate STUDY.json
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cli.hpp"
#include "sweep/export.hpp"
#include "override_options.hpp"
#include "sweep/study.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace {

struct PlanArgs {
    std::string study;
    std::uint64_t limit = 10;
    std::string format = "table";
    bool force = false;
    bool strict = false;
    bool allow_ref_outside = false;
    StudyOverrides overrides;
};

// Numbers as the shortest text that reads back as the same double, as export writes them.
std::string cell(const json& value) {
    if (value.is_number_float()) return shortest_text(value.get<double>());
    return value.is_string() ? value.get<std::string>() : value.dump();
}

void plan(const PlanArgs& args, Context& context) {
    const Study study = load_study(args.study, {.allow_ref_outside = args.allow_ref_outside, .overrides = args.overrides, .over_run_limit = args.force});
    const auto model = resolve_model(study, context.registry);
    std::vector<ValidationWarning> warnings;
    const RunPlan run_plan = validate_study(study, *model, {.force = args.force, .warnings = &warnings});
    report_warnings(warnings, args.strict);
    const std::uint64_t shown = std::min<std::uint64_t>(args.limit, run_plan.run_count());

    json axes = json::array();
    std::vector<std::string> headers;
    for (const auto& axis : run_plan.axes()) {
        json a = {{"pointer", axis.pointer}, {"kind", std::string(to_string(axis.kind))}, {"size", axis.size()}};
        json params = json::array();
        if (axis.kind == Axis::Kind::cases) {
            params.push_back(axis.case_column);
            headers.push_back(axis.case_column);
        }
        for (const auto& p : axis.params) {
            params.push_back(p.path.text());
            headers.push_back(p.path.text());
        }
        a["params"] = params;
        axes.push_back(a);
    }
    json runs = json::array();
    for (std::uint64_t id = 0; id < shown; ++id) {
        json point = run_plan.point(id);
        const auto idx = run_plan.indices(id);
        for (std::size_t a = 0; a < run_plan.axes().size(); ++a) {
            if (run_plan.axes()[a].kind == Axis::Kind::cases) point[run_plan.axes()[a].case_column] = idx[a];
        }
        runs.push_back({{"run_id", id}, {"values", point}});
    }
    const auto bytes = estimate_output_bytes(*model, run_plan, study.want_series);

    if (args.format == "json") {
        std::cout << json{{"study", study.name},
                          {"model", std::string(model->name())},
                          {"model_version", std::string(model->version())},
                          {"run_count", run_plan.run_count()},
                          {"axes", axes},
                          {"runs", runs},
                          {"estimated_output_bytes", bytes}}
                         .dump(2)
                  << '\n';
        return;
    }
    if (args.format == "csv") {
        std::cout << "run_id";
        for (const auto& h : headers) std::cout << ',' << h;
        std::cout << '\n';
        for (const auto& r : runs) {
            std::cout << r["run_id"].get<std::uint64_t>();
            for (const auto& h : headers) std::cout << ',' << cell(r["values"][h]);
            std::cout << '\n';
        }
        return;
    }
    std::cout << "study " << study.name << " (model " << model->name() << " " << model->version() << ")\n";
    std::cout << run_plan.run_count() << " runs; estimated output " << std::fixed << std::setprecision(1)
              << static_cast<double>(bytes) / 1e6 << " MB (uncompressed"
              << (study.want_series && !model->series().empty() ? "; series as compressed in trial runs" : "") << ")\n";
    for (const auto& a : axes) {
        std::cout << "  axis " << a["pointer"].get<std::string>() << " (" << a["kind"].get<std::string>() << ", "
                  << a["size"].get<std::size_t>() << "): ";
        std::string names;
        for (const auto& p : a["params"]) names += (names.empty() ? "" : ", ") + p.get<std::string>();
        std::cout << names << '\n';
    }
    std::cout << "first " << shown << " runs:\n  run_id";
    for (const auto& h : headers) std::cout << "  " << h;
    std::cout << '\n';
    for (const auto& r : runs) {
        std::cout << "  " << r["run_id"].get<std::uint64_t>();
        for (const auto& h : headers) std::cout << "  " << cell(r["values"][h]);
        std::cout << '\n';
    }
}

}  // namespace

void setup_plan(CLI::App& app, Context& context) {
    auto args = std::make_shared<PlanArgs>();
    auto* cmd = app.add_subcommand("plan", "dry run: run count, axes, first runs, estimated output size");
    cmd->add_option("study", args->study, "study file (JSON)")->required();
    cmd->add_option("--limit", args->limit, "how many runs to list")->default_val(10);
    cmd->add_option("--format", args->format, "table, csv or json")->check(CLI::IsMember({"table", "csv", "json"}));
    cmd->add_flag("--force", args->force, "allow more runs than the study's limit");
    cmd->add_flag("--strict", args->strict, "treat warnings (values outside the model's usual ranges) as errors");
    cmd->add_flag("--allow-ref-outside", args->allow_ref_outside, "let $ref read files outside the study's folder");
    add_override_options(cmd, args->overrides);
    cmd->callback([args, &context] { plan(*args, context); });
}

void setup_validate(CLI::App& app, Context& context) {
    auto study = std::make_shared<std::string>();
    auto outside = std::make_shared<bool>(false);
    auto strict = std::make_shared<bool>(false);
    auto overrides = std::make_shared<StudyOverrides>();
    auto* cmd = app.add_subcommand("validate", "check a study against its model's parameters (exit 0 ok, 2 bad)");
    cmd->add_option("study", *study, "study file (JSON)")->required();
    cmd->add_flag("--allow-ref-outside", *outside, "let $ref read files outside the study's folder");
    cmd->add_flag("--strict", *strict, "treat warnings (values outside the model's usual ranges) as errors");
    add_override_options(cmd, *overrides);
    cmd->callback([study, outside, strict, overrides, &context] {
        const Study s = load_study(*study, {.allow_ref_outside = *outside, .overrides = *overrides});
        const auto model = resolve_model(s, context.registry);
        std::vector<ValidationWarning> warnings;
        const RunPlan p = validate_study(s, *model, {.warnings = &warnings});
        report_warnings(warnings, *strict);
        std::cout << *study << ": ok (" << p.run_count() << " runs of model " << model->name() << ")\n";
    });
}

}  // namespace sweep::cli
