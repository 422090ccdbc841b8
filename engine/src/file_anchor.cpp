#include "file_anchor.hpp"

#include <vector>

#include "file_params.hpp"

namespace sweep::file_anchor {
namespace fs = std::filesystem;

namespace {

using file_params::escaped;
using file_params::FileParam;
using file_params::walk;

// The base directory a name in `object` is taken from, anchored onto `folder`.
fs::path base_of(const json& object, const FileParam& p, const fs::path& folder) {
    if (p.base_dir_key.empty()) return folder;
    const auto base = object.find(p.base_dir_key);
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
    auto params = file_params::of(model);
    if (params.empty()) return {};
    return [params = std::move(params), folder = std::move(folder)](json& input) {
        for (const auto& p : params) {
            walk(input, p, 0, "", [&](json& object, const std::string&) {
                const std::string& key = p.tokens.back();
                if (!p.base_dir_key.empty()) {
                    object[p.base_dir_key] = base_of(object, p, folder).string();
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
    for (const auto& p : file_params::of(model)) {
        walk(input, p, 0, "", [&](const json& object, const std::string& pointer) {
            const std::string& key = p.tokens.back();
            const std::string given = object.at(key).get<std::string>();
            const fs::path name = given;
            out.push_back(
                {pointer + "/" + escaped(key), given, name.is_absolute() ? name : (base_of(object, p, folder) / name).lexically_normal()});
        });
    }
    return out;
}

}  // namespace sweep::file_anchor
