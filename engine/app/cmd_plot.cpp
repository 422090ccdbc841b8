// sweep plot OUT.h5 [--kind nrmm|impact|dlc|series|sensitivity | --x PARAM --y OUTPUT [--hue P] [--col P]]
// [-o DIR] [--run-id N[,N...]] [--series NAME] [--format png|pdf|svg] [--title TEXT]:
// renders plots with scripts/plot.py under Debian's python3 (matplotlib, h5py). plot.py owns the
// checks of the results file and the kind, so `plot.py` run by hand says the same as `sweep plot`.
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <vector>

#include "cli.hpp"
#include "data_dir.hpp"
#include "sweep/error.hpp"

namespace sweep::cli {
namespace {

constexpr const char* python = "/usr/bin/python3";

std::filesystem::path plot_script() { return python_dir() / "plot.py"; }

// fork/exec (no shell: file names pass through untouched); the child's exit code, or 2 if it died.
int run_child(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::cout.flush();
    const pid_t pid = fork();
    if (pid < 0) throw InputError("", std::string("cannot start ") + python + ": " + std::strerror(errno));
    if (pid == 0) {
        execv(argv[0], argv.data());
        // only async-signal-safe calls between fork and _exit
        const char message[] = "sweep: cannot run /usr/bin/python3\n";
        [[maybe_unused]] const auto written = write(STDERR_FILENO, message, sizeof message - 1);
        _exit(Exit::bad_input);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) throw InputError("", std::string("waiting for plot.py: ") + std::strerror(errno));
    }
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    std::cerr << "sweep: plot.py was killed by signal " << WTERMSIG(status) << '\n';
    return Exit::bad_input;
}

}  // namespace

void setup_plot(CLI::App& app, Context& context) {
    struct Args {
        std::string results, kind, output_dir, series, run_ids, x, y, hue, col, format, title;
    };
    auto args = std::make_shared<Args>();
    auto* cmd = app.add_subcommand("plot", "plot a results file as PNG, PDF or SVG (scripts/plot.py, Debian matplotlib)");
    cmd->add_option("results", args->results, "the results file (OUT.h5)")->required();
    cmd->add_option("--kind", args->kind,
                    "nrmm (obstacle table heat maps), impact (train coupler force vs speed), dlc (DYMOL load "
                    "coefficient vs speed), series (one run's history) or sensitivity (the indices of sweep analyze); "
                    "default: from the file's model");
    cmd->add_option("-o,--output-dir", args->output_dir, "folder for the PNG files (default: next to the results file)");
    cmd->add_option("--run-id", args->run_ids, "run(s) whose history --kind series plots, e.g. 3 or 3,8,12 overlaid (default: the first ok run)");
    cmd->add_option("--series", args->series, "the /series name --kind series plots");
    cmd->add_option("--x", args->x, "any study: the parameter on the x axis (with --y)");
    cmd->add_option("--y", args->y, "any study: the output on the y axis (with --x)");
    cmd->add_option("--hue", args->hue, "with --x/--y: a line per value of this parameter");
    cmd->add_option("--col", args->col, "with --x/--y: a panel per value of this parameter");
    cmd->add_option("--format", args->format, "png (default), pdf or svg");
    cmd->add_option("--title", args->title, "the figure's title (default: the study's name and what is plotted)");
    cmd->callback([args, &context] {
        if (access(python, X_OK) != 0) {
            throw FileInputError(python, "", "not found (sweep plot needs Debian's python3 with python3-matplotlib and python3-h5py)");
        }
        const auto script = plot_script();
        if (!std::filesystem::is_regular_file(script)) {
            throw FileInputError(script.string(), "", "not found (sweep plot runs plot.py from PREFIX/share/sweep/python beside an installed sweep, else from the source tree it was built from)");
        }
        std::vector<std::string> argv{python, script.string(), args->results};
        if (!args->kind.empty()) argv.insert(argv.end(), {"--kind", args->kind});
        if (!args->output_dir.empty()) argv.insert(argv.end(), {"-o", args->output_dir});
        // "--opt=value": a value starting with '-' stays a value for plot.py's argparse
        auto pass = [&argv](const char* flag, const std::string& value) {
            if (!value.empty()) argv.push_back(std::string(flag) + "=" + value);
        };
        pass("--run-id", args->run_ids);
        pass("--series", args->series);
        pass("--x", args->x);
        pass("--y", args->y);
        pass("--hue", args->hue);
        pass("--col", args->col);
        pass("--format", args->format);
        pass("--title", args->title);
        context.exit_code = run_child(argv);
    });
}

}  // namespace sweep::cli
