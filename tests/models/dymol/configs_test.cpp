// The example studies configs/dymol-*.json: every run of every study passes check() and runs ok.
// The engine is not used: $ref is inlined and the axes expanded here (values and cases only, the
// kinds these studies use), so a broken example study fails in the model's own tests.
#include <gtest/gtest.h>

#include <fstream>

#include "models/dymol/plugin.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json load(const fs::path& file) {
    std::ifstream in(file);
    return json::parse(in);
}

void inline_refs(json& node, const fs::path& dir) {
    if (node.is_object() && node.contains("$ref")) {
        const fs::path target = dir / node.at("$ref").get<std::string>();
        node = load(target);
        inline_refs(node, target.parent_path());
        return;
    }
    if (node.is_structured()) for (auto& child : node) inline_refs(child, dir);
}

void set_path(json& input, const std::string& dotted, const json& value) {
    std::string pointer = "/" + dotted;
    for (auto& c : pointer) if (c == '.') c = '/';
    input[json::json_pointer(pointer)] = value;
}

std::vector<json> expand(const json& study) {
    std::vector<json> runs{study.at("base")};
    for (const auto& axis : study.at("axes")) {
        std::vector<json> next;
        for (const auto& run : runs) {
            if (axis.contains("cases")) {
                for (const auto& c : axis.at("cases")) {
                    json r = run;
                    r.merge_patch(c);
                    next.push_back(r);
                }
            } else {
                for (const auto& v : axis.at("values")) {
                    json r = run;
                    set_path(r, axis.at("param").get<std::string>(), v);
                    next.push_back(r);
                }
            }
        }
        runs = std::move(next);
    }
    return runs;
}

std::vector<fs::path> dymol_studies() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(SWEEP_SOURCE_DIR) / "configs")) {
        const auto name = e.path().filename().string();
        if (name.rfind("dymol-", 0) == 0 && e.path().extension() == ".json") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

TEST(DymolConfigs, EveryRunOfEveryExampleStudyRuns) {
    const auto model = sweep::models::make_dymol_model();
    const auto studies = dymol_studies();
    ASSERT_GE(studies.size(), 3u);
    const fs::path cwd = fs::current_path();
    // Relative profile paths are relative to the study file's folder: the engine anchors them there
    // (file_anchor); this test hands the model the inputs itself, from that folder.
    fs::current_path(fs::path(SWEEP_SOURCE_DIR) / "configs");
    for (const auto& file : studies) {
        json study = load(file);
        EXPECT_EQ(study.at("model"), "dymol") << file;
        inline_refs(study, file.parent_path());
        const auto runs = expand(study);
        for (std::size_t i = 0; i < runs.size(); ++i) {
            ASSERT_NO_THROW(model->check(runs[i])) << file << " run " << i;
            const auto r = model->run(runs[i], {});
            EXPECT_TRUE(r.ok()) << file << " run " << i << ": " << r.message << "\n" << runs[i].dump();
        }
        std::printf("%s: %zu runs ok\n", file.filename().c_str(), runs.size());
    }
    fs::current_path(cwd);
}

TEST(DymolConfigs, GeometrySpeedStudyIsTheFullGrid) {
    json study = load(fs::path(SWEEP_SOURCE_DIR) / "configs" / "dymol-crossing-geometry-speed.json");
    EXPECT_EQ(expand(study).size(), 4u * 4u * 3u * 6u);
}

}  // namespace
