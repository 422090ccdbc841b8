#include "read_outputs.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

namespace sweep::models::command {
namespace {

std::optional<std::string> slurp(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string trim(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    if (first == std::string::npos) return "";
    return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> non_empty_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (!trim(line).empty()) lines.push_back(trim(line));
    }
    return lines;
}

// The whole text as a number ("nan" and "inf" included: the engine flags non-finite outputs).
std::optional<double> number(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
    return v;
}

// `values` by name, checked against the declarations in their order.
ReadOutputs pick(const std::map<std::string, std::string>& found, const std::vector<OutputDecl>& declared, const std::string& where) {
    ReadOutputs out;
    for (const auto& decl : declared) {
        auto it = found.find(decl.name);
        if (it == found.end()) return {{}, where + " has no output \"" + decl.name + "\""};
        auto v = number(it->second);
        if (!v) return {{}, where + ": output \"" + decl.name + "\" is " + it->second.substr(0, 80) + ", expected a number"};
        out.values.push_back(*v);
    }
    return out;
}

ReadOutputs from_json(const std::string& text, const std::vector<OutputDecl>& declared, const std::string& where) {
    const json doc = json::parse(text, nullptr, false);
    if (doc.is_discarded() || !doc.is_object()) return {{}, where + " is not a JSON object"};
    std::map<std::string, std::string> found;
    for (const auto& [key, value] : doc.items()) found[key] = value.dump();  // a string keeps its quotes: not a number
    return pick(found, declared, where);
}

ReadOutputs from_key_values(const std::string& text, const std::vector<OutputDecl>& declared, const std::string& where) {
    std::map<std::string, std::string> found;
    for (const auto& line : non_empty_lines(text)) {
        if (line.front() == '#') continue;
        const auto eq = line.find('=');
        if (eq == std::string::npos) return {{}, where + ": expected \"name = value\" lines, got \"" + line.substr(0, 80) + "\""};
        found[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
    }
    return pick(found, declared, where);
}

ReadOutputs from_last_line(const std::string& text, const std::vector<OutputDecl>& declared) {
    const auto lines = non_empty_lines(text);
    if (lines.empty()) return {{}, "stdout is empty"};
    std::string line = lines.back();
    for (char& c : line)
        if (c == ',' || c == '\t') c = ' ';
    std::istringstream words(line);
    std::map<std::string, std::string> found;
    std::size_t n = 0;
    for (std::string word; words >> word; ++n) {
        if (n < declared.size()) found[declared[n].name] = word;
    }
    if (n != declared.size()) {
        return {{},
                "the last line of stdout has " + std::to_string(n) + " values, expected " + std::to_string(declared.size()) +
                    " (the declared outputs in order): \"" + lines.back().substr(0, 80) + "\""};
    }
    return pick(found, declared, "the last line of stdout");
}

}  // namespace

ReadOutputs read_outputs(const CommandSpec& spec, const std::vector<OutputDecl>& declared, const std::filesystem::path& workdir,
                         const std::filesystem::path& stdout_file) {
    if (spec.output == OutputKind::stdout_last_line) return from_last_line(slurp(stdout_file).value_or(""), declared);
    auto text = slurp(workdir / spec.output_file);
    if (!text) return {{}, "the program wrote no " + spec.output_file};
    return spec.output == OutputKind::json_file ? from_json(*text, declared, spec.output_file)
                                                : from_key_values(*text, declared, spec.output_file);
}

std::string last_lines(const std::filesystem::path& file, std::size_t lines) {
    const auto all = non_empty_lines(slurp(file).value_or(""));
    std::string out;
    for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) {
        out += (out.empty() ? "" : " | ") + all[i].substr(0, 200);
    }
    return out;
}

}  // namespace sweep::models::command
