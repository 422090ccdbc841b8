// sweep merge OUT.h5 PART.h5... [--force]: shard files of one study into one complete file.
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "sweep/error.hpp"
#include "sweep/provenance.hpp"
#include "sweep/results.hpp"
#include "sweep/study_io.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;

void setup_merge(CLI::App& app, Context& context) {
    struct Args {
        std::string out;
        std::vector<std::string> parts;
        bool force = false;
        bool quiet = false;
    };
    auto args = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("merge", "combine shard files of one study into one file (every run exactly once)");
    cmd->add_option("out", args->out, "merged results file to write")->required();
    cmd->add_option("parts", args->parts, "shard files")->required();
    cmd->add_flag("--force", args->force, "overwrite an existing output");
    cmd->add_flag("-q,--quiet", args->quiet, "no summary");
    cmd->callback([args, &context] {
        if (fs::exists(args->out) && !args->force) {
            throw FileInputError(args->out, "", "the output exists (pass --force to overwrite it)");
        }
        Study study = study_from_results(args->parts.front());
        const auto model = resolve_model(study, context.registry);
        const RunPlan plan = validate_study(study, *model, {.force = true});
        const Selection whole{plan.run_count(), 0, 1};
        std::vector<fs::path> parts(args->parts.begin(), args->parts.end());
        json provenance = build_provenance();
        provenance["command_line"] = context.command_line;
        provenance["started_utc"] = utc_now_iso8601();
        provenance["merged_parts"] = static_cast<std::int64_t>(parts.size());
        if (fs::path(args->out).has_parent_path()) fs::create_directories(fs::path(args->out).parent_path());
        const auto report = assemble(parts, args->out, study, *model, plan, whole, provenance,
                                     {.allow_missing = false, .keep_part_provenance = true});
        if (!args->quiet) {
            std::cerr << "sweep: merged " << parts.size() << " parts into " << args->out << ": " << report.rows << " runs\n";
        }
    });
}

}  // namespace sweep::cli
