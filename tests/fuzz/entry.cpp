#include "entry.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "models/register_all.hpp"
#include "sweep/registry.hpp"
#include "sweep/results.hpp"
#include "sweep/study.hpp"
#include "sweep/study_io.hpp"
#include "sweep/validate.hpp"

namespace sweep::h5 {
void set_damage_check_timeout(double base_seconds);  // engine/src/h5.hpp (private to the engine, and it needs hdf5.h)
}

namespace sweep::fuzz {
namespace fs = std::filesystem;
namespace {

const Registry& registry() {
    static const Registry r(models::all_models());
    return r;
}

// One scratch file per process and suffix, rewritten for every input (importers and HDF5 read
// paths, not memory). Lives in $TMPDIR, which scripts/fuzz points at its own work folder.
class Scratch {
public:
    explicit Scratch(const std::string& suffix)
        : path_(fs::temp_directory_path() / ("sweep-fuzz-" + std::to_string(::getpid()) + suffix)) {}
    ~Scratch() {
        std::error_code ignored;
        fs::remove(path_, ignored);
    }
    const fs::path& write(std::string_view bytes) const {
        std::ofstream out(path_, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) throw std::runtime_error("fuzz: cannot write the scratch file " + path_.string());
        return path_;
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
    if (from.empty()) return text;
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
        text.replace(at, from.size(), to);
    }
    return text;
}

template <class F>
Outcome guarded(F&& f, const fs::path& scratch = {}) {
    try {
        f();
        return "ok";
    } catch (const std::exception& e) {
        return replace_all(e.what(), scratch.string(), "INPUT");
    }
}

}  // namespace

Outcome study(std::string_view text) {
    // A fixed, existing study path: $ref resolves against it and error texts do not vary.
    static const fs::path file = fs::path(SWEEP_SOURCE_DIR) / "configs" / "fuzz.json";
    return guarded([&] {
        const Study s = parse_study(std::string(text), file);
        const auto model = resolve_model(s, registry());
        static_cast<void>(validate_study(s, *model));
    });
}

Outcome importer(const std::string& name, std::string_view bytes) {
    for (const auto& model : registry().models()) {
        for (const auto& i : model->importers()) {
            if (i.name != name) continue;
            static const Scratch scratch(".dat");
            const auto& path = scratch.write(bytes);
            return guarded([&] { static_cast<void>(i.read(path)); }, path);
        }
    }
    throw std::invalid_argument("fuzz: no importer named \"" + name + "\"");
}

Outcome results(std::string_view bytes) {
    // A file that hangs HDF5 is reported damaged after 2 s, within the fuzzer's -timeout=10.
    static const bool short_timeout = [] { h5::set_damage_check_timeout(2.0); return true; }();
    static_cast<void>(short_timeout);
    static const Scratch scratch(".h5");
    const auto& path = scratch.write(bytes);
    return guarded(
        [&] {
            static_cast<void>(read_summary(path));
            static_cast<void>(read_table(path));
            static_cast<void>(study_from_results(path));
        },
        path);
}

}  // namespace sweep::fuzz
