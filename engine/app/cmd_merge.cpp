// sweep merge OUT.h5 PART... [--force]: shard files of one study into one complete file. A PART is
// a results file, a folder (its *.h5 files) or @LIST (a file naming one part a line): a merge of
// 10^4 parts needs no command line of 10^4 words.
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli.hpp"
#include "submission.hpp"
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

// "; resubmit array tasks 2,5 with: cd '...' && sbatch --array=2,5 array.sbatch" when the parts
// are a sweep submit array's (their folder has its submit.json), else nothing.
std::string resubmit_hint(const fs::path& folder, const std::vector<std::uint64_t>& shards) {
    const auto submission = read_submission(folder.empty() ? fs::path(".") : folder);
    if (!submission) return {};
    const auto tasks = tasks_of(*submission, shards);
    return std::string("; resubmit array ") + (tasks.size() == 1 ? "task " : "tasks ") + index_list(tasks) +
           " with: " + resubmit_line(*submission, tasks) + " (sweep status lists every shard), then merge again";
}

// Parts named (by a list, say) that are not there: a task that has not finished or has failed.
void require_present(const std::vector<fs::path>& parts) {
    std::vector<fs::path> absent;
    for (const auto& part : parts)
        if (!fs::exists(part)) absent.push_back(part);
    if (absent.empty()) return;
    std::string names;
    for (std::size_t i = 0; i < absent.size() && i < 8; ++i) names += (i ? ", " : "") + absent[i].filename().string();
    if (absent.size() > 8) names += ", ...";
    std::vector<std::uint64_t> shards;
    const auto submission = read_submission(absent.front().parent_path().empty() ? fs::path(".") : absent.front().parent_path());
    for (std::uint64_t k = 0; submission && k < submission->shards; ++k) {
        for (const auto& part : absent)
            if (fs::absolute(part) == submission->part(k)) shards.push_back(k);
    }
    throw FileInputError(absent.front().string(), "",
                         "no such part (" + std::to_string(absent.size()) + " of the " + std::to_string(parts.size()) +
                             " parts named are not there: " + names + ")" +
                             (shards.size() == absent.size() ? resubmit_hint(absent.front().parent_path(), shards) : std::string()));
}

// Shard files of one cut of the study ("shard": "K/N" in each part's provenance) with some K in no
// part: which shards to run again (and, for a sweep submit array, which tasks to resubmit).
void require_every_shard(const std::vector<fs::path>& parts, const std::vector<json>& provenance, std::uint64_t run_count) {
    std::uint64_t n = 0;
    std::vector<bool> seen;
    for (const auto& p : provenance) {
        const std::string shard = p.value("shard", std::string());
        std::uint64_t k = 0, count = 0;
        const char* end = shard.data() + shard.size();
        const auto [slash, e1] = std::from_chars(shard.data(), end, k);
        if (e1 != std::errc() || slash == end || *slash != '/') return;
        const auto [rest, e2] = std::from_chars(slash + 1, end, count);
        if (e2 != std::errc() || rest != end || count == 0) return;
        if (n == 0) n = count, seen.assign(count, false);
        if (count != n || k >= n || seen[k]) return;  // several cuts, or a repeated shard: the assembly says which runs
        seen[k] = true;
    }
    std::vector<std::uint64_t> missing;
    std::uint64_t runs = 0;
    for (std::uint64_t k = 0; k < n; ++k) {
        if (!seen[k]) missing.push_back(k), runs += Selection{run_count, k, n}.rows();
    }
    if (missing.empty()) return;
    std::string list = index_list(missing);
    throw InputError("", "no part holds " + std::string(missing.size() == 1 ? "shard " : "shards ") + list + " of " + std::to_string(n) +
                             " (" + std::to_string(runs) + " of " + std::to_string(run_count) + " runs): run " +
                             (missing.size() == 1 ? "it with sweep run STUDY --shard " + std::to_string(missing.front())
                                                  : std::string("them with sweep run STUDY --shard K")) +
                             "/" + std::to_string(n) + resubmit_hint(parts.front().parent_path(), missing));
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
        require_present(parts);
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
        require_every_shard(parts, part_provenance, plan.run_count());
        const auto report = assemble(parts, out, study, *model, plan, whole, provenance,
                                     {.allow_missing = false, .keep_part_provenance = true});
        if (!args->quiet) {
            std::cerr << "sweep: merged " << parts.size() << " parts into " << out.string() << ": " << report.rows << " runs\n";
        }
    });
}

}  // namespace sweep::cli
