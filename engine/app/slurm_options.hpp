// The values `sweep submit` writes on #SBATCH lines, each checked against a conservative form so a
// line carries one option and nothing else (sbatch reads these lines itself, with its own rules
// for quotes and spaces): anything else is refused, never escaped.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace sweep::cli {

// "sweep-" + the study's name with every byte outside [A-Za-z0-9._-] replaced by '_', at most
// `job_name_max` bytes in all.
inline constexpr std::size_t job_name_max = 64;
std::string slurm_job_name(std::string_view study_name);

// Throw InputError("--partition" / "--time" / "--cpus-per-task", the expected form) when a value
// is not one Slurm accepts. An empty partition or time means "not given" and passes.
void check_partition(const std::string& partition);
void check_time_limit(const std::string& time);
void check_cpus_per_task(unsigned cpus);
// --account and --qos: one name of letters, digits, '.', '_' and '-'; --mem: a whole number with an
// optional unit K, M, G or T (megabytes without one, as sbatch reads it). Empty passes.
void check_account(const std::string& account);
void check_qos(const std::string& qos);
void check_memory(const std::string& memory);
// --sbatch-option: one long sbatch option, "--name" or "--name=value", the value of letters, digits
// and . _ , : = @ + / & | ! [ ] - (no space, quote, backslash, '#', '$' or control byte: nothing
// sbatch or bash would read as more than the one option). The options sweep writes itself
// (--array, --output, --chdir, ...) and those with a flag of their own (--time, ...) are refused.
void check_sbatch_option(const std::string& option);

// True when Slurm would read a byte of `dir` as a filename pattern if it were a job's working
// directory ('%' substitutions, '\' escapes): Slurm 22.05 expands the working directory together
// with a relative --output, so the log would be opened somewhere else and the launch fail.
bool slurm_reads_as_pattern(const std::filesystem::path& dir);

}  // namespace sweep::cli
