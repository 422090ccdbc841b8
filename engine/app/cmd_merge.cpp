// sweep merge OUT.h5 PART.h5... [--force]: shard files of one study into one complete file.
#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "sweep/error.hpp"
#include "sweep/identity.hpp"
#include "sweep/output_lock.hpp"
#include "sweep/output_path.hpp"
#include "sweep/provenance.hpp"
#include "sweep/results.hpp"
#include "sweep/reuse.hpp"
#include "sweep/study_io.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;

namespace {

// Every part must be of the first one's run identity: the model, the study's runs, the input files.
void require_one_identity(const std::vector<fs::path>& parts) {
    const RunIdentity first = stored_identity(parts.front());
    const std::string remedy = "; cannot merge parts of different studies";
    for (std::size_t k = 1; k < parts.size(); ++k) {
        const auto d = identity_difference(first, stored_identity(parts[k]));
        if (!d) continue;
        const std::string part = parts[k].string(), other = parts.front().string();
        switch (d->kind) {
        case IdentityDifference::Kind::model:
            throw FileInputError(part, "", "was written by another model than " + other + " (model " + d->detail + ")" + remedy);
        case IdentityDifference::Kind::study:
            throw FileInputError(part, "", "comes from another study than " + other + " (" + d->detail + ")" + remedy);
        case IdentityDifference::Kind::input_file:
            throw FileInputError(d->path, "", "the runs of " + other + " read this input file as " + describe_input(d->before) + ", those of " +
                                                  part + " as " + describe_input(d->after) + "; cannot merge runs of different inputs");
        }
    }
}

}  // namespace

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
        std::vector<fs::path> parts(args->parts.begin(), args->parts.end());
        std::vector<CommandInput> inputs;
        for (const auto& part : parts) inputs.push_back({part, "a part being merged"});
        const fs::path out = check_output_path(args->out, inputs);
        if (out.has_parent_path()) fs::create_directories(out.parent_path());
        const OutputLock lock(out);  // before the output is looked at
        remove_stale_temporaries(out);
        if (fs::exists(out) && !args->force) {
            throw FileInputError(out.string(), "", "the output exists (pass --force to overwrite it)");
        }
        require_one_identity(parts);
        Study study = study_from_results(parts.front());
        const auto model = resolve_model(study, context.registry);
        const RunPlan plan = validate_study(study, *model, {.force = true});
        const Selection whole{plan.run_count(), 0, 1};
        json provenance = build_provenance();
        provenance["command_line"] = context.command_line;
        provenance["started_utc"] = utc_now_iso8601();
        provenance["merged_parts"] = static_cast<std::int64_t>(parts.size());
        std::vector<json> part_provenance;  // the parts' --reuse counts, summed for sweep info
        for (const auto& part : parts) part_provenance.push_back(read_summary(part).provenance);
        sum_reuse_provenance(provenance, part_provenance);
        const auto report = assemble(parts, out, study, *model, plan, whole, provenance,
                                     {.allow_missing = false, .keep_part_provenance = true});
        if (!args->quiet) {
            std::cerr << "sweep: merged " << parts.size() << " parts into " << out.string() << ": " << report.rows << " runs\n";
        }
    });
}

}  // namespace sweep::cli
