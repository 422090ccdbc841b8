// Errors that carry where they happened and the exit code they end the process with, so the CLI
// has one catch and prints
//   sweep: FILE: /json/pointer: what is wrong (expected ...)
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sweep {

// The exit codes of the `sweep` command (README, "Exit codes").
enum ExitCode : int {
    exit_ok = 0,
    exit_some_failed = 1,  // some runs failed, were flagged or did not run
    exit_bad_input = 2,    // a study, a model input, an option or an output the user can fix
    exit_interrupted = 3,  // Ctrl-C or SIGTERM: the journal keeps what finished
    exit_internal = 4,     // a bug in sweep: the message asks for a report
};

// Every error sweep throws on purpose: a message for the user and the exit code it ends with.
class Error : public std::runtime_error {
public:
    Error(const std::string& what, ExitCode code) : std::runtime_error(what), code_(code) {}
    ExitCode exit_code() const noexcept { return code_; }

private:
    ExitCode code_;
};

// Bad user input: a study, a model input or a legacy deck. `pointer` is an RFC 6901 JSON pointer
// relative to the document being read (a model throws pointers relative to its own input; the engine
// rebases them onto the study file), or "line N" for card-image decks.
class InputError : public Error {
public:
    InputError(std::string pointer, std::string message)
        : Error(pointer.empty() ? message : pointer + ": " + message, exit_bad_input),
          pointer_(std::move(pointer)), message_(std::move(message)) {}
    const std::string& pointer() const noexcept { return pointer_; }
    const std::string& message() const noexcept { return message_; }

private:
    std::string pointer_;
    std::string message_;
};

// Bad input tied to a file: what() is "FILE: /pointer: message". Not an InputError: a catch of
// InputError rebases pointers, which a FileInputError has already placed in its file.
class FileInputError : public Error {
public:
    FileInputError(std::string file, std::string pointer, std::string message)
        : Error(file + ": " + (pointer.empty() ? message : pointer + ": " + message), exit_bad_input),
          file_(std::move(file)), pointer_(std::move(pointer)), message_(std::move(message)) {}
    const std::string& file() const noexcept { return file_; }
    const std::string& pointer() const noexcept { return pointer_; }
    const std::string& message() const noexcept { return message_; }
    // Further mistakes found in the same pass ("FILE: /pointer: message" each), reported with
    // this one so a user fixes them at once; what() is the first alone.
    const std::vector<std::string>& also() const noexcept { return also_; }
    FileInputError& with_also(std::vector<std::string> more) {
        also_ = std::move(more);
        return *this;
    }

private:
    std::string file_;
    std::string pointer_;
    std::string message_;
    std::vector<std::string> also_;
};

// Failure writing or reading a results file; names the file and the HDF5 object (exit 2: a full
// disk, a read-only folder or a damaged file is the user's to fix).
class OutputError : public Error {
public:
    explicit OutputError(const std::string& what) : Error(what, exit_bad_input) {}
};

// A broken invariant inside sweep: not the user's input. The message says so and asks for a report.
class InternalError : public Error {
public:
    explicit InternalError(const std::string& what) : Error(what, exit_internal) {}
};

}  // namespace sweep
