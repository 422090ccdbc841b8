#include "file_params.hpp"

namespace sweep::file_params {
namespace {

std::vector<std::string> split_pattern(const std::string& pattern) {
    std::vector<std::string> tokens;
    std::string key;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
        if (pattern[i] == '.' || pattern.compare(i, 2, "[]") == 0) {
            if (!key.empty()) tokens.push_back(key);
            key.clear();
            if (pattern[i] == '[') tokens.emplace_back("[]"), ++i;
        } else {
            key += pattern[i];
        }
    }
    if (!key.empty()) tokens.push_back(key);
    return tokens;
}

}  // namespace

std::vector<FileParam> of(const Model& model) {
    std::vector<FileParam> out;
    for (const auto& decl : model.parameters()) {
        if (!decl.is_file) continue;
        FileParam p{split_pattern(decl.path), decl.path, "", decl.file_base_dir};
        if (p.tokens.empty()) continue;
        if (!p.base_dir_key.empty()) {
            const auto dot = decl.path.rfind('.');
            p.base_dir_pattern = (dot == std::string::npos ? "" : decl.path.substr(0, dot + 1)) + p.base_dir_key;
        }
        out.push_back(std::move(p));
    }
    return out;
}

std::string escaped(const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    return out;
}

}  // namespace sweep::file_params
