// The command model as the engine sees it. The registry holds a generic instance (for `sweep
// models command`); for_study() returns the instance a study runs with: its declared outputs, its
// top-level input keys, its folder and its template, read once.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "child.hpp"
#include "declarations.hpp"
#include "models/command/plugin.hpp"
#include "read_outputs.hpp"
#include "render.hpp"
#include "spawn.hpp"
#include "spec.hpp"
#include "workdir.hpp"

namespace sweep::models {
namespace {

using namespace sweep::models::command;
namespace fs = std::filesystem;

// FNV-1a 64 in hex: a run's work folder's name (of its input: the same whatever the thread count),
// a template's or a program's fingerprint.
std::string input_hash(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
    return out;
}

// The template's text; refused outside the study folder (a study must not make sweep read any file).
std::string read_template(const fs::path& study_dir, const std::string& name) {
    std::error_code error;
    const fs::path file = fs::weakly_canonical(study_dir / name, error);
    const fs::path folder = fs::weakly_canonical(study_dir, error);
    const auto rel = file.lexically_relative(folder);
    if (rel.empty() || *rel.begin() == "..") {
        throw InputError("/command/input/template", "template " + file.string() + " is outside the study's folder " + folder.string());
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError("/command/input/template", "cannot read template " + file.string() + ": " + std::strerror(errno));
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

json without_command(const json& input) {
    json model_input = input;
    model_input.erase("command");
    return model_input;
}

// How a finished child went, as the failure reason ("" when it exited 0).
std::string child_problem(const SpawnResult& ended, double limit_s) {
    switch (ended.end) {
    case SpawnResult::End::not_started: return ended.error;
    case SpawnResult::End::timed_out:
        return "the program ran past its time limit of " + format_number(limit_s) + " s (process group killed)";
    case SpawnResult::End::signaled:
        return "the program was killed by signal " + std::to_string(ended.code) + " (" + strsignal(ended.code) + ")";
    case SpawnResult::End::exited: return ended.code == 0 ? "" : "the program exited with status " + std::to_string(ended.code);
    }
    return "";
}

class CommandModel final : public Model {
public:
    CommandModel() : parameters_(command_parameters()) {}
    CommandModel(const json& base, fs::path study_dir) : parameters_(study_parameters(base)), study_dir_(std::move(study_dir)) {
        if (!base.contains("command")) throw InputError("/command", "missing required field (expected the program to run)");
        const InputView command = command_view(base);
        const CommandSpec spec = parse_spec(command);
        outputs_ = parse_declared_outputs(command);
        if (spec.input == InputKind::template_file) {
            template_name_ = spec.template_name;
            template_text_ = read_template(study_dir_, template_name_);
        }
        version_ = study_version(spec);
        specialised_ = true;
    }

    std::string_view name() const override { return "command"; }
    std::string_view version() const override { return version_; }
    std::string_view description() const override { return "any simulator executable: argv, input file and outputs declared in the study"; }
    const std::vector<ParameterDecl>& parameters() const override { return parameters_; }
    const std::vector<OutputDecl>& outputs() const override { return outputs_; }

    std::shared_ptr<const Model> for_study(const json& base, const fs::path& study_dir) const override {
        return std::make_shared<CommandModel>(base, study_dir);
    }

    void check(const json& input) const override {
        const CommandSpec spec = checked_spec(input);
        const json model_input = without_command(input);
        const Lookup lookup = lookup_for(model_input, "/work", "run");
        try {
            const auto env = child_environment(spec, lookup);
            resolve_program(child_argv(spec, lookup).front(), env, study_dir_);
        } catch (const std::invalid_argument& e) {
            throw InputError("/command/argv", e.what());
        }
        if (spec.input == InputKind::template_file) {
            try {
                render(template_text_, lookup);
            } catch (const std::invalid_argument& e) {
                throw InputError("/command/input/template", std::string(e.what()) + " in " + template_name_);
            }
        }
    }

    RunResult run(const json& input, const RunContext& context) const override {
        const CommandSpec spec = checked_spec(input);
        const json model_input = without_command(input);
        WorkDir workdir(input_hash(input.dump()));
        RunResult result;
        std::string problem;
        try {
            problem = launch(spec, model_input, workdir.path(), context, result);
        } catch (const std::exception& e) {
            problem = e.what();
        }
        if (problem.empty()) return result;
        workdir.keep();
        const auto stderr_tail = last_lines(workdir.path() / "stderr.txt", 5);
        if (!stderr_tail.empty()) problem += "; stderr: " + stderr_tail;
        problem += "; work folder kept: " + workdir.path().string();
        RunResult failed;
        failed.fail(result.outcome == Outcome::ok ? Outcome::error : result.outcome, problem);
        return failed;
    }

private:
    // The model's version and what the runs' numbers depend on beyond the study's text: the
    // template and a program named by path (a changed one is another identity: no resume mixes
    // the old program's results with the new one's). A program found on PATH is not hashed.
    std::string study_version(const CommandSpec& spec) const {
        std::string version = "1.0.0";
        if (!template_text_.empty()) version += "+template." + input_hash(template_text_);
        const std::string program = spec.shell ? std::string() : spec.argv.front();
        if (program.find('/') == std::string::npos || program.find('{') != std::string::npos) return version;
        std::ifstream in(fs::path(program).is_absolute() ? fs::path(program) : study_dir_ / program, std::ios::binary);
        if (!in) return version;  // check() reports a missing program, with its pointer
        std::ostringstream bytes;
        bytes << in.rdbuf();
        return version + "+program." + input_hash(bytes.str());
    }

    CommandSpec checked_spec(const json& input) const {
        if (!specialised_) throw InputError("/command", "the command model runs only inside a study (its declarations come from it)");
        if (!input.contains("command")) throw InputError("/command", "missing required field (expected the program to run)");
        CommandSpec spec = parse_spec(command_view(input));
        if (spec.input == InputKind::template_file && spec.template_name != template_name_) {
            throw InputError("/command/input/template",
                             "the template cannot differ from run to run (the study's base names " + template_name_ + ")");
        }
        return spec;
    }

    Lookup lookup_for(const json& model_input, const fs::path& workdir, std::string input_file) const {
        return [&model_input, workdir, input_file](const std::string& key) -> std::optional<std::string> {
            if (key == "workdir") return workdir.string();
            if (key == "name") return workdir.filename().string();
            if (key == "input_file") return input_file.empty() ? std::nullopt : std::optional((workdir / input_file).string());
            return value_text(model_input, key);
        };
    }

    // Writes the input, starts the program, reads its outputs into `result`; the failure reason
    // ("" on success), with result.outcome set to timeout for a timeout.
    std::string launch(const CommandSpec& spec, const json& model_input, const fs::path& workdir, const RunContext& context,
                       RunResult& result) const {
        const Lookup lookup = lookup_for(model_input, workdir, spec.input_file);
        if (spec.input != InputKind::none) {
            std::ofstream file(workdir / spec.input_file, std::ios::binary);
            file << (spec.input == InputKind::json_file ? model_input.dump(2) + "\n" : render(template_text_, lookup));
            if (!file.flush()) return "cannot write " + (workdir / spec.input_file).string();
        }
        SpawnRequest request;
        request.env = child_environment(spec, lookup);
        request.argv = child_argv(spec, lookup);
        request.program = resolve_program(request.argv.front(), request.env, study_dir_);
        request.cwd = workdir;
        request.stdout_file = workdir / "stdout.txt";
        request.stderr_file = workdir / "stderr.txt";
        const auto limit = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(spec.timeout_s));
        const auto now = std::chrono::steady_clock::now();
        request.deadline = context.deadline - now < limit ? context.deadline : now + limit;
        const SpawnResult ended = spawn_and_wait(request);
        if (ended.end == SpawnResult::End::timed_out) result.outcome = Outcome::timeout;
        if (auto problem = child_problem(ended, spec.timeout_s); !problem.empty()) return problem;
        ReadOutputs read = read_outputs(spec, outputs_, workdir, request.stdout_file);
        if (!read.problem.empty()) return read.problem;
        for (std::uint32_t o = 0; o < read.values.size(); ++o) result.set(o, read.values[o]);
        return "";
    }

    std::vector<ParameterDecl> parameters_;
    std::vector<OutputDecl> outputs_;
    fs::path study_dir_;
    std::string template_name_, template_text_;
    std::string version_ = "1.0.0";
    bool specialised_ = false;
};

}  // namespace

std::shared_ptr<const sweep::Model> make_command_model() { return std::make_shared<CommandModel>(); }

}  // namespace sweep::models
