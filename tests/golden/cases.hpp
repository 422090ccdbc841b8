// The reference runs behind each answer file, and how one run becomes a record.
//
// Every case is run with its histories (RunContext::want_series) and stored with them, whole or as a
// digest (answer_file.hpp); the golden test also runs it without them and requires the same outcome,
// message and scalars bit for bit, so the answer files hold the series-off path (the engine's default)
// too.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "answer_file.hpp"
#include "sweep/model.hpp"

namespace golden {

enum class Histories { full, digest };

struct Case {
    std::string name;
    nlohmann::json input;
    Histories histories = Histories::digest;
};

struct AnswerSet {
    std::string stem;   // the answer file is data/<stem>.txt
    std::string model;  // registry name
    std::vector<std::string> header;
    std::vector<Case> cases;
};

// The stems of every answer file, in a fixed order.
const std::vector<std::string>& answer_set_stems();

// The cases of one answer file, built from the reference inputs under `source_dir` (configs/,
// tests/data/) with `model`'s importers where the input is a legacy deck. Throws std::runtime_error
// for an unknown stem.
AnswerSet answer_set(const std::string& stem, const sweep::Model& model, const std::filesystem::path& source_dir);

// run() as the engine's runner calls it: an InputError is an invalid_input run, any other exception
// an error run, with what() as the message.
sweep::RunResult run_like_the_engine(const sweep::Model& model, const nlohmann::json& input, bool want_series);

// The record of one run: outcome (to_string), message, every scalar (indexed ones named with the
// index in place of {i}), every series whole or as a digest.
Record record_of(const sweep::Model& model, const sweep::RunResult& result, const std::string& name, Histories histories);

}  // namespace golden
