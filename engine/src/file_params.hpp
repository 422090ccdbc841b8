// The declared input-file parameters of a model (ParameterDecl::is_file) and the walk that finds
// the names they hold in a run's input: what the run identity hashes (identity.cpp) and what the
// study's folder anchors (file_anchor.cpp).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/model.hpp"

namespace sweep::file_params {

// "profile.measured.file" -> profile, measured, file ("[]" for any element of an array).
struct FileParam {
    std::vector<std::string> tokens;
    std::string pattern;           // the declared path
    std::string base_dir_pattern;  // the declared path of its base-directory key, "" without one
    std::string base_dir_key;      // ParameterDecl::file_base_dir: the sibling key names are taken from
};

std::vector<FileParam> of(const Model& model);

std::string escaped(const std::string& key);  // an RFC 6901 pointer token

// Calls visit(object, pointer) for each object of `node` (json or const json) holding the
// parameter's last key as a string; `pointer` is the object's RFC 6901 pointer.
template <class Json, class Visit>
void walk(Json& node, const FileParam& p, std::size_t i, const std::string& pointer, Visit&& visit) {
    const std::string& token = p.tokens[i];
    if (token == "[]") {
        if (!node.is_array()) return;
        for (std::size_t k = 0; k < node.size(); ++k) walk(node[k], p, i + 1, pointer + "/" + std::to_string(k), visit);
        return;
    }
    if (!node.is_object()) return;
    const auto it = node.find(token);
    if (it == node.end()) return;
    if (i + 1 < p.tokens.size()) return walk(*it, p, i + 1, pointer + "/" + escaped(token), visit);
    if (it->is_string()) visit(node, pointer);
}

}  // namespace sweep::file_params
