#include "slurm_options.hpp"

#include <regex>

#include "sweep/error.hpp"

namespace sweep::cli {

namespace {

bool portable_name_byte(char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
}

}  // namespace

std::string slurm_job_name(std::string_view study_name) {
    std::string name = "sweep-";
    for (const char c : study_name) {
        if (name.size() == job_name_max) break;
        name += portable_name_byte(c) ? c : '_';
    }
    return name;
}

void check_partition(const std::string& partition) {
    static const std::regex form(R"([A-Za-z0-9._-]+(,[A-Za-z0-9._-]+)*)");
    if (partition.empty() || std::regex_match(partition, form)) return;
    throw InputError("--partition", "expected a Slurm partition name of letters, digits, '.', '_' and '-', "
                                    "or several separated by commas (e.g. debug or short,long)");
}

void check_time_limit(const std::string& time) {
    // The forms sbatch documents; each field a whole number of at most 9 digits (Slurm reads ints).
    static const std::regex form(R"([0-9]{1,9}(:[0-9]{1,9}){0,2}|[0-9]{1,9}-[0-9]{1,9}(:[0-9]{1,9}){0,2}|[Uu][Nn][Ll][Ii][Mm][Ii][Tt][Ee][Dd]|[Ii][Nn][Ff][Ii][Nn][Ii][Tt][Ee])");
    if (time.empty() || std::regex_match(time, form)) return;
    throw InputError("--time", "expected a Slurm time limit: minutes, minutes:seconds, hours:minutes:seconds, days-hours, "
                               "days-hours:minutes, days-hours:minutes:seconds, UNLIMITED or INFINITE (e.g. 90, 02:00:00, 1-12)");
}

void check_cpus_per_task(unsigned cpus) {
    if (cpus == 0) throw InputError("--cpus-per-task", "expected a whole number of CPUs per task >= 1");
}

bool slurm_reads_as_pattern(const std::filesystem::path& dir) {
    return dir.native().find_first_of("%\\") != std::string::npos;
}

}  // namespace sweep::cli
