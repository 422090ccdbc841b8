#include "submission.hpp"

#include <algorithm>
#include <fstream>

#include <nlohmann/json.hpp>

#include "batch_scripts.hpp"
#include "shell_quote.hpp"
#include "sweep/error.hpp"
#include "sweep/id_ranges.hpp"

namespace sweep::cli {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* manifest_name = "submit.json";

std::uint64_t count_at(const json& manifest, const char* key, const fs::path& file) {
    if (!manifest.contains(key) || !manifest[key].is_number_unsigned() || manifest[key].get<std::uint64_t>() == 0) {
        throw FileInputError(file.string(), std::string("/") + key, "expected a whole number >= 1 (written by sweep submit)");
    }
    return manifest[key].get<std::uint64_t>();
}

std::string id_at(const json& manifest, const char* key) {
    return manifest.contains(key) && manifest[key].is_string() ? manifest[key].get<std::string>() : std::string();
}

}  // namespace

fs::path Submission::part(std::uint64_t shard) const { return scripts / part_file_name(shard, shards); }

fs::path Submission::output() const {
    std::string name = scripts.string();
    return name.size() > 6 && name.ends_with(".slurm") ? fs::path(name.substr(0, name.size() - 6)) : scripts / "merged.h5";
}

void write_submission(const Submission& s) {
    const json manifest = {{"format", "sweep-submit"},
                           {"run_count", s.run_count},
                           {"shards", s.shards},
                           {"tasks", s.tasks},
                           {"array_job", s.array_job.empty() ? json(nullptr) : json(s.array_job)},
                           {"merge_job", s.merge_job.empty() ? json(nullptr) : json(s.merge_job)}};
    const fs::path path = s.scripts / manifest_name;
    std::ofstream out(path);
    out << manifest.dump(2) << '\n';
    out.close();
    if (!out) throw FileInputError(path.string(), "", "cannot write the submission's description");
}

std::optional<Submission> read_submission(const fs::path& scripts) {
    const fs::path path = scripts / manifest_name;
    std::ifstream in(path);
    if (!in) return std::nullopt;
    const json manifest = json::parse(in, nullptr, false);
    if (!manifest.is_object()) throw FileInputError(path.string(), "", "expected the JSON object sweep submit writes");
    Submission s;
    s.scripts = fs::absolute(scripts);
    s.run_count = count_at(manifest, "run_count", path);
    s.shards = count_at(manifest, "shards", path);
    s.tasks = count_at(manifest, "tasks", path);
    s.array_job = id_at(manifest, "array_job");
    s.merge_job = id_at(manifest, "merge_job");
    return s;
}

std::vector<std::uint64_t> tasks_of(const Submission& submission, const std::vector<std::uint64_t>& shards) {
    std::vector<std::uint64_t> tasks;
    for (const auto k : shards) tasks.push_back(k % submission.tasks);
    std::sort(tasks.begin(), tasks.end());
    tasks.erase(std::unique(tasks.begin(), tasks.end()), tasks.end());
    return tasks;
}

std::string index_list(const std::vector<std::uint64_t>& sorted) { return id_ranges(sorted, ","); }

std::string resubmit_line(const Submission& submission, const std::vector<std::uint64_t>& tasks) {
    return "cd " + shell_quote(submission.scripts.string()) + " && sbatch --array=" + index_list(tasks) + " array.sbatch";
}

}  // namespace sweep::cli
