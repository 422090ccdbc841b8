// sweep submit's pieces: the bash quoting (read back by a real bash), the checks of the #SBATCH
// values, and the exact text of the scripts.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <stdlib.h>

#include <gtest/gtest.h>

#include "batch_scripts.hpp"
#include "shell_quote.hpp"
#include "slurm_options.hpp"
#include "subprocess.hpp"
#include "sweep/error.hpp"

namespace sweep::cli {
namespace {

// A fresh empty folder, removed at the end: the working directory of the bash runs, where a
// payload that ran would leave its file.
class ScratchFolder {
public:
    ScratchFolder() {
        std::string pattern = (std::filesystem::temp_directory_path() / "sweep-quote-XXXXXX").string();
        if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
        path_ = pattern;
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    ~ScratchFolder() { std::filesystem::remove_all(path_); }
    const std::filesystem::path& path() const { return path_; }
    bool empty() const { return std::filesystem::is_empty(path_); }

private:
    std::filesystem::path path_;
};

// What bash makes of the quoted word: printf prints its one argument unchanged.
std::string bash_reads(const std::string& text, const ScratchFolder& cwd) {
    const auto r = capture({"bash", "-c", "printf %s " + shell_quote(text)}, cwd.path());
    EXPECT_EQ(r.status, 0) << r.err;
    return r.out;
}

TEST(ShellQuote, WrapsInSingleQuotesAndSplicesEachQuote) {
    EXPECT_EQ(shell_quote("plain"), "'plain'");
    EXPECT_EQ(shell_quote(""), "''");
    EXPECT_EQ(shell_quote("it's"), "'it'\\''s'");
    EXPECT_EQ(shell_quote("''"), "''\\'''\\'''");
    EXPECT_EQ(shell_quote("$(x) `y` \\ \"\n"), "'$(x) `y` \\ \"\n'");
    EXPECT_EQ(shell_quote("a\r\nb"), "'a'$'\\r''\nb'");  // never "\r\n" in a script: sbatch refuses one
}

TEST(ShellQuote, BashReadsBackEveryByteButNulAndRunsNothing) {
    const ScratchFolder scratch;
    std::string every_byte;
    for (int c = 1; c < 256; ++c) every_byte += static_cast<char>(c);
    EXPECT_EQ(bash_reads(every_byte, scratch), every_byte);
    const std::vector<std::string> hostile = {
        "", "'", "\\'", "x'\"; touch PWNED; echo \"", "$(touch PWNED)", "`touch PWNED`", "'; touch PWNED; '", "a\nb\n", "\n",
        "-n", "!!", "${HOME}", "*", "~", "a b\tc", "'$(id)'\\''", "%a%j%%", "\r\n", "\r", "'\r'"};
    for (const auto& text : hostile) EXPECT_EQ(bash_reads(text, scratch), text) << text;
    EXPECT_TRUE(scratch.empty());
}

TEST(SlurmJobName, KeepsPortableBytesReplacesTheRestBoundsLength) {
    EXPECT_EQ(slurm_job_name("grid-1.v_2"), "sweep-grid-1.v_2");
    EXPECT_EQ(slurm_job_name("a b'\"$(x)`y`;\n%\xff"), "sweep-a_b____x__y_____");
    EXPECT_EQ(slurm_job_name(""), "sweep-");
    const std::string long_name = slurm_job_name(std::string(200, 'n'));
    EXPECT_EQ(long_name.size(), job_name_max);
    EXPECT_EQ(long_name, "sweep-" + std::string(job_name_max - 6, 'n'));
}

std::string message_of(void (*check)(const std::string&), const std::string& value) {
    try {
        check(value);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

TEST(CheckTimeLimit, AcceptsSlurmsFormsOnly) {
    for (const std::string ok : {"", "90", "0", "90:30", "02:00:00", "1-12", "1-12:30", "1-12:30:15", "UNLIMITED", "infinite", "Unlimited"}) {
        EXPECT_EQ(message_of(check_time_limit, ok), "accepted") << ok;
    }
    const std::string expected = "--time: expected a Slurm time limit: minutes, minutes:seconds, hours:minutes:seconds, days-hours, "
                                 "days-hours:minutes, days-hours:minutes:seconds, UNLIMITED or INFINITE (e.g. 90, 02:00:00, 1-12)";
    for (const std::string bad : {"1:2:3:4", "1-", "-1", "1-2-3", "1-2:3:4:5", "01:00 ", " 90", "90\n", "1h", "1.5", "abc",
                                  "$(touch X)", "90;touch X", "1234567890", "unlimitedx"}) {
        EXPECT_EQ(message_of(check_time_limit, bad), expected) << bad;
    }
}

TEST(CheckPartition, AcceptsNamesAndCommaListsOnly) {
    for (const std::string ok : {"", "debug", "short,long", "gpu-a100_x.2"}) EXPECT_EQ(message_of(check_partition, ok), "accepted") << ok;
    const std::string expected = "--partition: expected a Slurm partition name of letters, digits, '.', '_' and '-', "
                                 "or several separated by commas (e.g. debug or short,long)";
    for (const std::string bad : {"a b", "debug;touch X", "de\nbug", ",", "a,", ",a", "a,,b", "$(x)", "debug\n#SBATCH --x", "p'q"}) {
        EXPECT_EQ(message_of(check_partition, bad), expected) << bad;
    }
}

TEST(CheckCpusPerTask, AtLeastOne) {
    EXPECT_NO_THROW(check_cpus_per_task(1));
    try {
        check_cpus_per_task(0);
        FAIL() << "0 accepted";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(), "--cpus-per-task: expected a whole number of CPUs per task >= 1");
    }
}

TEST(SlurmReadsAsPattern, PercentAndBackslash) {
    EXPECT_FALSE(slurm_reads_as_pattern("/w/a b'$(x)`y`\n.h5.slurm"));
    EXPECT_TRUE(slurm_reads_as_pattern("/w/a%j.h5.slurm"));
    EXPECT_TRUE(slurm_reads_as_pattern("/w/a\\b.h5.slurm"));
}

BatchJob example_job() {
    return BatchJob{.job_name = "sweep-grid", .partition = "debug", .time = "1-00:30", .cpus_per_task = 2, .tasks = 3, .shards = 3,
                    .sweep = "/opt/it's/sweep", .study = "/w/grid.json", .scripts = "/w/out\n.h5.slurm", .output = "/w/out\n.h5",
                    .allow_ref_outside = true};
}

TEST(BatchScripts, ArrayScriptText) {
    EXPECT_EQ(array_script(example_job()),
              "#!/bin/bash\n"
              "#SBATCH --job-name=sweep-grid\n"
              "#SBATCH --partition=debug\n"
              "#SBATCH --time=1-00:30\n"
              "#SBATCH --array=0-2\n"
              "#SBATCH --cpus-per-task=2\n"
              "#SBATCH --output=task-%a.log\n"
              "# Written by sweep submit. Task K runs shard K/3 of the study (run_id % 3 == K) into\n"
              "# part-K-of-3.h5 and logs to task-K.log, both in this script's folder: the job's working directory\n"
              "# when submitted from there. Resubmit failed tasks from this folder with\n"
              "# sbatch --array=K,... array.sbatch\n"
              "set -u\n"
              "sweep='/opt/it'\\''s/sweep'\n"
              "study='/w/grid.json'\n"
              "parts='/w/out\n.h5.slurm'\n"
              "k=${SLURM_ARRAY_TASK_ID}\n"
              "\"$sweep\" run \"$study\" -o \"$parts/part-$k-of-3.h5\" --shard \"$k/3\" -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume --quiet "
              "--allow-ref-outside\n"
              "rc=$?\n"
              "# 1 = the shard finished with some failed runs (recorded): still a success for the merge\n"
              "if [ \"$rc\" -le 1 ]; then exit 0; fi\n"
              "exit \"$rc\"\n");
}

TEST(BatchScripts, MergeScriptText) {
    BatchJob job = example_job();
    job.partition.clear();
    job.time.clear();
    EXPECT_EQ(merge_script(job),
              "#!/bin/bash\n"
              "#SBATCH --job-name=sweep-grid\n"
              "#SBATCH --cpus-per-task=1\n"
              "#SBATCH --output=merge.log\n"
              "# Written by sweep submit. Merges the array's parts (named in parts.list) into the results file\n"
              "# and logs to merge.log in this script's folder: the job's working directory when submitted from\n"
              "# there. Resubmit from this folder with sbatch merge.sbatch\n"
              "set -eu\n"
              "sweep='/opt/it'\\''s/sweep'\n"
              "parts='/w/out\n.h5.slurm'\n"
              "out='/w/out\n.h5'\n"
              "\"$sweep\" merge \"$out\" \"@$parts/parts.list\" --force\n");
    EXPECT_EQ(parts_list(job), "part-0-of-3.h5\npart-1-of-3.h5\npart-2-of-3.h5\n");
}

// Past the cluster's MaxArraySize: 5 shards on 2 tasks, task T runs shards T, T+2, T+4 in turn.
TEST(BatchScripts, SeveralShardsATaskScriptText) {
    BatchJob job = example_job();
    job.partition.clear();
    job.time.clear();
    job.allow_ref_outside = false;
    job.tasks = 2;
    job.shards = 5;
    EXPECT_EQ(array_script(job),
              "#!/bin/bash\n"
              "#SBATCH --job-name=sweep-grid\n"
              "#SBATCH --array=0-1\n"
              "#SBATCH --cpus-per-task=2\n"
              "#SBATCH --output=task-%a.log\n"
              "# Written by sweep submit. The study is cut into 5 shards (shard K: run_id % 5 == K), more than\n"
              "# the cluster's MaxArraySize lets one array hold: task T runs shards T, T+2, T+4, ... in turn into\n"
              "# part-K-of-5.h5 and logs to task-T.log, all in this script's folder: the job's working\n"
              "# directory when submitted from there. Shard K is task K % 2; resubmit failed tasks from this folder\n"
              "# with sbatch --array=T,... array.sbatch (their finished shards are kept: --resume)\n"
              "set -u\n"
              "sweep='/opt/it'\\''s/sweep'\n"
              "study='/w/grid.json'\n"
              "parts='/w/out\n.h5.slurm'\n"
              "status=0\n"
              "k=${SLURM_ARRAY_TASK_ID}\n"
              "while [ \"$k\" -lt 5 ]; do\n"
              "    \"$sweep\" run \"$study\" -o \"$parts/part-$k-of-5.h5\" --shard \"$k/5\" -j \"${SLURM_CPUS_PER_TASK:-1}\" --resume --quiet\n"
              "    rc=$?\n"
              "    # 1 = the shard finished with some failed runs (recorded): still a success for the merge\n"
              "    if [ \"$rc\" -gt 1 ]; then\n"
              "        echo \"sweep: shard $k/5 failed (exit $rc); resubmit from this folder with: sbatch --array=${SLURM_ARRAY_TASK_ID} array.sbatch\" >&2\n"
              "        status=$rc\n"
              "    fi\n"
              "    k=$((k + 2))\n"
              "done\n"
              "exit \"$status\"\n");
    EXPECT_EQ(parts_list(job), "part-0-of-5.h5\npart-1-of-5.h5\npart-2-of-5.h5\npart-3-of-5.h5\npart-4-of-5.h5\n");
}

TEST(Capture, SeparatesStdoutAndStderrAndReportsTheStatus) {
    const auto r = capture({"bash", "-c", "printf out; printf err >&2; exit 3"});
    EXPECT_EQ(r.status, 3);
    EXPECT_EQ(r.out, "out");
    EXPECT_EQ(r.err, "err");
}

TEST(Capture, ArgvArrivesUnparsed) {
    const std::string hostile = "a b'\"$(touch PWNED)`x`;\n*";
    const auto r = capture({"printf", "%s|%s", hostile, "--"});
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, hostile + "|--");
}

TEST(Capture, RunsInTheGivenFolder) {
    const auto r = capture({"pwd", "-P"}, "/usr/bin");
    EXPECT_EQ(r.out, "/usr/bin\n");
    const auto missing = capture({"pwd"}, "/no/such/folder");
    EXPECT_EQ(missing.status, 127);
    EXPECT_EQ(missing.err, "cannot start pwd in /no/such/folder: No such file or directory");
}

TEST(Capture, LargeOutputOnBothPipesDoesNotBlock) {
    const auto r = capture({"bash", "-c", "head -c 300000 /dev/zero >&2; head -c 500000 /dev/zero; head -c 300000 /dev/zero >&2"});
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out.size(), 500000u);
    EXPECT_EQ(r.err.size(), 600000u);
}

TEST(Capture, AProgramThatCannotStartIs127) {
    const auto r = capture({"sweep-no-such-program"});
    EXPECT_EQ(r.status, 127);
    EXPECT_EQ(r.err, "cannot start sweep-no-such-program: No such file or directory");
    EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace sweep::cli
