#include "sweep/identity.hpp"

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "file_params.hpp"
#include "h5.hpp"
#include "sweep/error.hpp"
#include "sweep/hash.hpp"

namespace sweep {
namespace fs = std::filesystem;

namespace {

using file_params::FileParam;

// Whether `inner` is `outer` or below it ("profile" holds "profile.measured.file").
bool covers(const std::string& outer, const std::string& inner) {
    return inner.rfind(outer, 0) == 0 && (inner.size() == outer.size() || inner[outer.size()] == '.' || inner[outer.size()] == '[');
}

// Whether an axis can change where a declared file parameter points.
bool moves_files(const Axis& axis, const std::vector<FileParam>& params) {
    for (const auto& p : params) {
        for (const auto& param : axis.params) {
            const auto swept = param.path.pattern();
            if (covers(swept, p.pattern) || (!p.base_dir_pattern.empty() && covers(swept, p.base_dir_pattern))) return true;
        }
        for (const auto& c : axis.cases) {
            if (c.is_object() && c.contains(p.tokens.front())) return true;
        }
    }
    return false;
}

void collect(const json& input, const FileParam& p, std::set<std::string>& out) {
    file_params::walk(input, p, 0, "", [&](const json& node, const std::string&) {
        fs::path file = node.at(p.tokens.back()).get<std::string>();
        const auto base = p.base_dir_key.empty() ? node.end() : node.find(p.base_dir_key);
        if (file.is_relative() && base != node.end() && base->is_string()) file = fs::path(base->get<std::string>()) / file;
        out.insert(file.string());
    });
}

// Every file path the runs read: the inputs of every combination of the axes that move files
// (the others at their first value).
std::set<std::string> files_read(const Model& model, const RunPlan& plan) {
    std::set<std::string> paths;
    const auto params = file_params::of(model);
    if (params.empty() || plan.run_count() == 0) return paths;
    const auto& axes = plan.axes();
    std::vector<std::uint64_t> stride(axes.size(), 1);
    for (std::size_t a = axes.size(); a-- > 1;) stride[a - 1] = stride[a] * axes[a].size();
    std::vector<std::size_t> moving;
    std::uint64_t combinations = 1;
    for (std::size_t a = 0; a < axes.size(); ++a) {
        if (!moves_files(axes[a], params)) continue;
        moving.push_back(a);
        combinations *= axes[a].size();
    }
    json work;
    for (std::uint64_t k = 0; k < combinations; ++k) {
        std::uint64_t run_id = 0, rest = k;
        for (auto a = moving.rbegin(); a != moving.rend(); ++a) {
            run_id += rest % axes[*a].size() * stride[*a];
            rest /= axes[*a].size();
        }
        plan.fill_input(run_id, work);
        for (const auto& p : params) collect(work, p, paths);
    }
    return paths;
}

}  // namespace

InputFile hash_input_file(const std::string& path) {
    InputFile file{path, -1, ""};
    std::error_code ec;
    if (fs::is_directory(path, ec)) return file;
    std::ifstream in(path, std::ios::binary);
    if (!in) return file;
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) return file;
    const std::string bytes = content.str();
    file.size = static_cast<std::int64_t>(bytes.size());
    file.sha256 = sha256_hex(bytes);
    return file;
}

struct RunFileFinder::Params {
    std::vector<FileParam> list;
};

RunFileFinder::RunFileFinder(const Model& model) : params_(std::make_unique<Params>(Params{file_params::of(model)})) {}
RunFileFinder::~RunFileFinder() = default;
bool RunFileFinder::any() const noexcept { return !params_->list.empty(); }

std::vector<std::string> RunFileFinder::files(const json& input) const {
    std::set<std::string> paths;
    for (const auto& p : params_->list) collect(input, p, paths);
    return {paths.begin(), paths.end()};
}

json run_deciding_part(const json& study_document) {
    json out = study_document;
    if (!out.is_object()) return out;
    for (const auto field : fields_deciding_no_run) out.erase(std::string(field));
    return out;
}

std::vector<InputFile> input_files_from_json(const json& list) {
    std::vector<InputFile> out;
    if (!list.is_array()) return out;
    for (const auto& f : list) {
        if (!f.is_object()) continue;
        out.push_back({f.value("path", std::string()), f.value("size", std::int64_t{-1}), f.value("sha256", std::string())});
    }
    return out;
}

json RunIdentity::inputs_json() const {
    json list = json::array();
    for (const auto& f : inputs) list.push_back({{"path", f.path}, {"size", f.size}, {"sha256", f.sha256}});
    return list;
}

std::string RunIdentity::sha256() const {
    const json all = {{"study", study}, {"model", model}, {"model_version", model_version}, {"input_files", inputs_json()}};
    return sha256_hex(canonical_dump(all));
}

RunIdentity run_identity(const Study& study, const Model& model, const RunPlan& plan) {
    RunIdentity id;
    id.study = run_deciding_part(study.document);
    id.model = std::string(model.name());
    id.model_version = std::string(model.version());
    for (const auto& path : files_read(model, plan)) id.inputs.push_back(hash_input_file(path));
    return id;
}

void bind_identity(Study& study, const RunIdentity& identity) {
    study.run_sha256 = identity.sha256();
    study.input_files = identity.inputs_json();
}

RunIdentity bound_identity(const Study& study, const Model& model) {
    RunIdentity id;
    id.study = run_deciding_part(study.document);
    id.model = std::string(model.name());
    id.model_version = std::string(model.version());
    id.inputs = input_files_from_json(study.input_files);
    return id;
}

RunIdentity stored_identity(const fs::path& results_file) {
    const std::string p = results_file.string();
    h5::File file = h5::File::open_read(p);
    if (h5::read_attr_string(file.id(), "format") != "sweep-results") {
        throw OutputError(p + ": not a sweep results file (no format = \"sweep-results\" attribute on /)");
    }
    RunIdentity id;
    h5::Handle group = h5::open_group(file.id(), "study", p);
    h5::Handle text(H5Dopen2(group.id(), "json", H5P_DEFAULT), H5Dclose, p + ": /study/json");
    const auto strings = h5::read_strings(text.id(), p + ": /study/json");
    try {
        id.study = run_deciding_part(json::parse(strings.empty() ? "{}" : strings.front()));
    } catch (const json::exception& e) {
        throw OutputError(p + ": /study/json is not JSON (" + e.what() + ")");
    }
    id.model = h5::read_attr_string(group.id(), "model");
    id.model_version = h5::read_attr_string(group.id(), "model_version");
    if (h5::exists(file.id(), "provenance")) {
        h5::Handle prov = h5::open_group(file.id(), "provenance", p);
        const auto inputs = h5::read_attr_string(prov.id(), "input_files");
        if (!inputs.empty()) id.inputs = input_files_from_json(json::parse(inputs, nullptr, false));
    }
    h5::Handle runs = h5::open_group(file.id(), "runs", p);
    id.shard_index = static_cast<std::uint64_t>(h5::read_attr_number(runs.id(), "shard_index").value_or(0));
    id.shard_count = static_cast<std::uint64_t>(h5::read_attr_number(runs.id(), "shard_count").value_or(1));
    return id;
}

std::string patch_summary(const json& before, const json& after) {
    std::string out;
    std::size_t shown = 0;
    for (const auto& op : json::diff(before, after)) {
        if (shown++ == 8) {
            out += ", ...";
            break;
        }
        out += (out.empty() ? "" : ", ") + op["op"].get<std::string>() + " " + op["path"].get<std::string>();
    }
    return out;
}

std::optional<IdentityDifference> identity_difference(const RunIdentity& before, const RunIdentity& after) {
    using Kind = IdentityDifference::Kind;
    if (before.model != after.model || before.model_version != after.model_version) {
        return IdentityDifference{Kind::model, before.model + " " + before.model_version, "", std::nullopt, std::nullopt};
    }
    if (before.study != after.study) return IdentityDifference{Kind::study, patch_summary(before.study, after.study), "", std::nullopt, std::nullopt};
    std::map<std::string, std::pair<std::optional<InputFile>, std::optional<InputFile>>> files;
    for (const auto& f : before.inputs) files[f.path].first = f;
    for (const auto& f : after.inputs) files[f.path].second = f;
    for (const auto& [path, sides] : files) {
        if (sides.first != sides.second) return IdentityDifference{Kind::input_file, "", path, sides.first, sides.second};
    }
    return std::nullopt;
}

std::string describe_input(const std::optional<InputFile>& file) {
    if (!file) return "not read";
    if (file->size < 0) return "unreadable";
    return std::to_string(file->size) + " bytes, sha256 " + file->sha256.substr(0, 16);
}

}  // namespace sweep
