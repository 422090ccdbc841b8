// sweep export OUT.h5 [-o FILE] [--columns a,b,...] [--where EXPR] [--partial] [--format csv|json]
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli.hpp"
#include "info_document.hpp"
#include "sweep/error.hpp"
#include "sweep/export.hpp"
#include "sweep/journal.hpp"
#include "sweep/output_path.hpp"
#include "sweep/provenance.hpp"
#include "sweep/results.hpp"
#include "sweep/study_io.hpp"
#include "sweep/validate.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;

namespace {

struct Args {
    std::string path, out, columns, where;
    std::string format = "csv";
    bool partial = false;
};

std::vector<std::string> split(const std::string& text) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (start <= text.size() && !text.empty()) {
        const auto comma = text.find(',', start);
        out.push_back(text.substr(start, comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

std::vector<fs::path> batches_in(const fs::path& folder) {
    std::vector<fs::path> out;
    for (const auto& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("batch-", 0) == 0 && entry.path().extension() == ".h5") out.push_back(entry.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// A file removed when the export ends, however it ends.
struct Scratch {
    fs::path path;
    ~Scratch() {
        std::error_code ec;
        fs::remove(path, ec);
    }
};

// An unfinished study: its journal's batches assembled (streaming, as at the end of a run) into a
// scratch file with the missing runs as "not run" rows, which the export then leaves out.
std::uint64_t assemble_journal(const fs::path& folder, const fs::path& scratch, const Registry& registry, std::uint64_t& total) {
    const auto batches = batches_in(folder);
    const JournalSummary journal = read_journal(folder);
    const auto& m = journal.manifest;
    Study study = batches.empty() ? parse_study(m.at("study").dump(2), folder / "journal.json", {.over_run_limit = true}) : study_from_results(batches.front());
    const auto model = resolve_model(study, registry);
    const RunPlan plan = validate_study(study, *model, {.force = true});
    const Selection selection{plan.run_count(), m.value("shard_index", 0ull), m.value("shard_count", 1ull)};
    total = selection.rows();
    json provenance = build_provenance();
    provenance["partial_export_of"] = folder.string();
    const auto report = assemble(batches, scratch, study, *model, plan, selection, provenance, {.allow_missing = true});
    return report.rows - report.missing.size();
}

// Text written nowhere: the rows --format json counts but does not list.
struct Discard : std::streambuf {
    int overflow(int c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

// --format json: what the CSV would hold, without its rows: the columns (in the CSV's order) with
// their unit, type, role and description, and how many rows it would have.
void print_metadata(const fs::path& source, const Args& args, const ExportOptions& options, const Context& context, std::ostream& out) {
    const ResultsSummary s = read_summary(source);
    std::uint64_t rows = s.rows;
    if (!options.columns.empty() || !options.where.empty() || options.skip_not_run) {
        Discard nowhere;
        std::ostream discard(&nowhere);
        rows = export_csv(source, discard, options, &context.registry).written;  // checks the names and counts the rows kept
    }
    const auto model = context.registry.find(s.model);
    const auto names = options.columns.empty() ? study_column_order(s, model.get()) : options.columns;
    std::vector<ColumnInfo> columns;
    for (const auto& name : names) {
        for (const auto& c : s.columns)
            if (c.name == name) columns.push_back(c);
    }
    json d = identity(args.path, s.study.value("name", std::string()), s.study_sha256, s.model, s.model_version, s.run_count, rows);
    d["columns"] = columns_json(columns);
    out << d.dump(2, ' ', false, json::error_handler_t::replace) << '\n';
}

void export_study(const Args& args, const Context& context) {
    const fs::path journal = fs::is_directory(args.path) ? fs::path(args.path) : Journal::folder_for(args.path);
    const bool finished = fs::is_regular_file(args.path);
    if (!finished && !args.partial && fs::is_directory(journal)) {
        throw FileInputError(
            args.path, "",
            "the study is not finished (its journal " + journal.string() + " holds the runs done so far: pass --partial to export those)");
    }
    const ExportOptions options{split(args.columns), args.where, !finished};
    std::optional<Scratch> scratch;
    fs::path source = args.path;
    std::uint64_t done = 0, total = 0;
    if (!finished && args.partial) {
        scratch.emplace(Scratch{fs::temp_directory_path() / ("sweep-export-" + std::to_string(::getpid()) + ".h5")});
        done = assemble_journal(journal, scratch->path, context.registry, total);
        source = scratch->path;
    }
    ExportReport report;
    auto write = [&](std::ostream& out) {
        if (args.format == "json")
            print_metadata(source, args, options, context, out);
        else
            report = export_csv(source, out, options, &context.registry);
    };
    if (args.out.empty()) {
        write(std::cout);
    } else {
        const auto out = check_output_path(args.out, {{args.path, "the results file being exported"}});
        remove_stale_temporaries(out);
        ReplacingFile file(out);
        write(file.stream());
        file.commit();
    }
    if (args.format == "json") return;
    if (scratch) {
        std::cerr << "sweep: " << journal.string() << ": the study is unfinished: " << done << " of " << total
                  << (total == 1 ? " run" : " runs") << " done, " << report.written << " exported\n";
    }
}

}  // namespace

void setup_export(CLI::App& app, Context& context) {
    auto args = std::make_shared<Args>();
    auto* cmd =
        app.add_subcommand("export", "write /runs as CSV (streamed: any number of runs in constant memory), or its columns as JSON");
    cmd->add_option("results", args->path, "results file (HDF5), or an unfinished study's output with --partial")->required();
    cmd->add_option("-o,--csv", args->out, "file to write (default: standard output)");
    cmd->add_option("--format", args->format,
                    "csv (the rows) or json (the columns' names, units, types, roles and descriptions and the row count)")
        ->check(CLI::IsMember({"csv", "json"}));
    cmd->add_option("--columns", args->columns, "comma-separated column names, in the order wanted (default: all, in study order)");
    cmd->add_option("--where", args->where,
                    "keep the rows where EXPR holds, e.g. 'speed_mph >= 30 and status == ok' (==, !=, <, <=, >, >=, and, or, not, "
                    "parentheses; numbers, 'strings', status names ok, failed, flagged, not_run)");
    cmd->add_flag("--partial", args->partial, "export the runs done so far of a study still running or interrupted (from its journal)");
    cmd->callback([args, &context] { export_study(*args, context); });
}

}  // namespace sweep::cli
