// Errors that carry where they happened, so the CLI can print
//   sweep: FILE: /json/pointer: what is wrong (expected ...)
#pragma once

#include <stdexcept>
#include <string>

namespace sweep {

// Bad user input: a study, a model input or a legacy deck. `pointer` is an RFC 6901 JSON pointer
// relative to the document being read (a model throws pointers relative to its own input; the engine
// rebases them onto the study file), or "line N" for card-image decks.
class InputError : public std::runtime_error {
public:
    InputError(std::string pointer, std::string message)
        : std::runtime_error(pointer.empty() ? message : pointer + ": " + message),
          pointer_(std::move(pointer)), message_(std::move(message)) {}
    const std::string& pointer() const noexcept { return pointer_; }
    const std::string& message() const noexcept { return message_; }

private:
    std::string pointer_;
    std::string message_;
};

// An InputError tied to a file: what() is "FILE: /pointer: message".
class FileInputError : public std::runtime_error {
public:
    FileInputError(std::string file, std::string pointer, std::string message)
        : std::runtime_error(file + ": " + (pointer.empty() ? message : pointer + ": " + message)),
          file_(std::move(file)), pointer_(std::move(pointer)), message_(std::move(message)) {}
    const std::string& file() const noexcept { return file_; }
    const std::string& pointer() const noexcept { return pointer_; }
    const std::string& message() const noexcept { return message_; }

private:
    std::string file_;
    std::string pointer_;
    std::string message_;
};

// Failure writing or reading a results file; names the file and the HDF5 object.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace sweep
