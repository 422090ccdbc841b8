#include "slurm_options.hpp"

#include <regex>
#include <utility>
#include <vector>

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

namespace {

void check_name(const std::string& value, const char* option, const char* what) {
    static const std::regex form(R"([A-Za-z0-9._-]+)");
    if (value.empty() || std::regex_match(value, form)) return;
    throw InputError(option, std::string("expected a Slurm ") + what + " name of letters, digits, '.', '_' and '-' (e.g. proj-123)");
}

// What sweep writes on its own lines, and what has a flag of its own: one value each.
std::string own_option(const std::string& name) {
    static const std::vector<std::pair<std::string, std::string>> own = {
        {"array", "sweep submit writes it (--tasks)"},
        {"output", "sweep submit writes it (the logs in the scripts folder)"},
        {"error", "sweep submit writes --output (the logs in the scripts folder)"},
        {"input", "the jobs read no input"},
        {"chdir", "the jobs run in the scripts folder"},
        {"job-name", "sweep submit names the jobs after the study"},
        {"cpus-per-task", "use --cpus-per-task"},
        {"wrap", "sweep submit writes the scripts"},
        {"dependency", "the merge depends on the array (afterok)"},
        {"parsable", "sweep submit passes it"},
        {"partition", "use --partition"},
        {"time", "use --time"},
        {"account", "use --account"},
        {"qos", "use --qos"},
        {"mem", "use --mem"}};
    for (const auto& [option, why] : own)
        if (option == name) return why;
    return {};
}

}  // namespace

void check_account(const std::string& account) { check_name(account, "--account", "account"); }

void check_qos(const std::string& qos) { check_name(qos, "--qos", "QOS"); }

void check_memory(const std::string& memory) {
    static const std::regex form(R"([0-9]{1,12}[KMGTkmgt]?)");
    if (memory.empty() || std::regex_match(memory, form)) return;
    throw InputError("--mem", "expected a Slurm memory size: a whole number of megabytes, or with a unit K, M, G or T (e.g. 4000, 16G)");
}

void check_sbatch_option(const std::string& option) {
    static const std::regex form(R"(--([a-z][a-z0-9-]*)(=[A-Za-z0-9._,:=@+/&|!\[\]-]+)?)");
    std::smatch match;
    if (!std::regex_match(option, match, form)) {
        throw InputError("--sbatch-option",
                         "expected one long sbatch option, --name or --name=value, the value of letters, digits and "
                         ". _ , : = @ + / & | ! [ ] - (e.g. --constraint=haswell, --gres=gpu:1, --exclusive)");
    }
    if (const auto why = own_option(match[1].str()); !why.empty()) {
        throw InputError("--sbatch-option", "--" + match[1].str() + " cannot be passed through: " + why);
    }
}

void check_cpus_per_task(unsigned cpus) {
    if (cpus == 0) throw InputError("--cpus-per-task", "expected a whole number of CPUs per task >= 1");
}

bool slurm_reads_as_pattern(const std::filesystem::path& dir) {
    return dir.native().find_first_of("%\\") != std::string::npos;
}

}  // namespace sweep::cli
