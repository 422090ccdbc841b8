// sweep merge OUT.h5 PART... [--force]: shard files of one study into one complete file. A PART is
// a results file, a folder (its *.h5 files) or @LIST (a file naming one part a line): a merge of
// 10^4 parts needs no command line of 10^4 words.
#include <algorithm>
#include <filesystem>
#include <fstream>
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

// The *.h5 files directly in a folder, in name order (hidden ones, such as temporaries, left out).
std::vector<fs::path> folder_parts(const fs::path& folder) {
    std::vector<fs::path> parts;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name.front() != '.' && entry.path().extension() == ".h5" && entry.is_regular_file()) parts.push_back(entry.path());
    }
    std::sort(parts.begin(), parts.end());
    if (parts.empty()) throw FileInputError(folder.string(), "", "holds no results files (*.h5) to merge");
    return parts;
}

// One part a line; blank lines are skipped. Relative names are of the list's folder: a list
// written beside its parts stays right wherever the merge runs.
std::vector<fs::path> listed_parts(const fs::path& list) {
    std::ifstream in(list);
    if (!in) throw FileInputError(list.string(), "", "cannot read this list of parts");
    std::vector<fs::path> parts;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        const fs::path part(line);
        parts.push_back(part.is_relative() ? list.parent_path() / part : part);
    }
    if (parts.empty()) throw FileInputError(list.string(), "", "names no parts to merge");
    return parts;
}

std::vector<fs::path> expand_parts(const std::vector<std::string>& args) {
    std::vector<fs::path> parts;
    for (const auto& arg : args) {
        std::vector<fs::path> more;
        if (arg.size() > 1 && arg.front() == '@') more = listed_parts(arg.substr(1));
        else if (fs::is_directory(arg)) more = folder_parts(arg);
        else more.emplace_back(arg);
        parts.insert(parts.end(), more.begin(), more.end());
    }
    return parts;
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
    cmd->add_option("parts", args->parts, "shard files, folders of them (their *.h5 files) or @LIST (one part a line)")->required();
    cmd->add_flag("--force", args->force, "overwrite an existing output");
    cmd->add_flag("-q,--quiet", args->quiet, "no summary");
    cmd->callback([args, &context] {
        const std::vector<fs::path> parts = expand_parts(args->parts);
        std::vector<CommandInput> inputs;
        for (const auto& part : parts) inputs.push_back({part, "a part being merged"});
        const fs::path out = check_output_path(args->out, inputs);
        if (out.has_parent_path()) fs::create_directories(out.parent_path());
        const OutputLock lock(out);  // before the output is looked at
        remove_stale_temporaries(out);
        if (fs::exists(out) && !args->force) {
            throw FileInputError(out.string(), "", "the output exists (pass --force to overwrite it)");
        }
        check_not_damaged(parts);
        require_one_identity(parts);
        Study study = study_from_results(parts.front());
        const auto model = resolve_model(study, context.registry);
        const RunPlan plan = validate_study(study, *model, {.force = true});
        const Selection whole{plan.run_count(), 0, 1};
        json provenance = build_provenance();
        provenance["command_line"] = context.command_line;
        provenance["started_utc"] = utc_now_iso8601();
        provenance["merged_parts"] = static_cast<std::int64_t>(parts.size());
        if (const auto* origin = context.registry.origin(study.model)) {
            provenance["model_plugin"] = origin->file;
            provenance["model_plugin_sha256"] = origin->sha256;
        }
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
