#include "file_anchor.hpp"

#include <vector>

namespace sweep::file_anchor {
namespace fs = std::filesystem;

namespace {

// A declared file parameter: its path split into keys and "[]" (any element), and the sibling key
// relative names are taken from.
struct FileParam {
    std::vector<std::string> tokens;
    std::string base_key;
};

std::vector<FileParam> file_params(const Model& model) {
    std::vector<FileParam> out;
    for (const auto& decl : model.parameters()) {
        if (!decl.is_file) continue;
        FileParam p{{}, decl.file_base_dir};
        std::string key;
        for (std::size_t i = 0; i < decl.path.size(); ++i) {
            if (decl.path[i] == '.' || decl.path.compare(i, 2, "[]") == 0) {
                if (!key.empty()) p.tokens.push_back(key);
                key.clear();
                if (decl.path[i] == '[') p.tokens.emplace_back("[]"), ++i;
            } else {
                key += decl.path[i];
            }
        }
        if (!key.empty()) p.tokens.push_back(key);
        if (!p.tokens.empty()) out.push_back(std::move(p));
    }
    return out;
}

std::string escaped(const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return out;
}

// Calls `visit(object, pointer)` for each object holding the parameter's last key as a string.
template <class Visit>
void walk(json& node, const FileParam& p, std::size_t i, const std::string& pointer, Visit&& visit) {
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

// The base directory a name in `object` is taken from, anchored onto `folder`.
fs::path base_of(const json& object, const FileParam& p, const fs::path& folder) {
    if (p.base_key.empty()) return folder;
    const auto base = object.find(p.base_key);
    if (base == object.end() || !base->is_string()) return folder;
    const fs::path given = base->get<std::string>();
    return given.is_absolute() ? given : (folder / given).lexically_normal();
}

}  // namespace

fs::path folder_of(const fs::path& study_file) {
    std::error_code ec;
    const fs::path folder = study_file.empty() ? fs::current_path() : fs::absolute(study_file, ec).parent_path();
    const fs::path canonical = fs::weakly_canonical(folder, ec);
    return ec ? folder.lexically_normal() : canonical;
}

std::function<void(json&)> anchor(const Model& model, fs::path folder) {
    auto params = file_params(model);
    if (params.empty()) return {};
    return [params = std::move(params), folder = std::move(folder)](json& input) {
        for (const auto& p : params) {
            walk(input, p, 0, "", [&](json& object, const std::string&) {
                const std::string& key = p.tokens.back();
                if (!p.base_key.empty()) {
                    object[p.base_key] = base_of(object, p, folder).string();
                    return;
                }
                const fs::path name = object[key].get<std::string>();
                if (name.is_relative()) object[key] = (folder / name).lexically_normal().string();
            });
        }
    };
}

std::vector<Named> named_files(const Model& model, const json& input, const fs::path& folder) {
    std::vector<Named> out;
    json copy = input;
    for (const auto& p : file_params(model)) {
        walk(copy, p, 0, "", [&](json& object, const std::string& pointer) {
            const std::string& key = p.tokens.back();
            const std::string given = object[key].get<std::string>();
            const fs::path name = given;
            out.push_back(
                {pointer + "/" + escaped(key), given, name.is_absolute() ? name : (base_of(object, p, folder) / name).lexically_normal()});
        });
    }
    return out;
}

}  // namespace sweep::file_anchor
