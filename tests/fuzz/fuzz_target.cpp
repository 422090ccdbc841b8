// One libFuzzer target; SWEEP_FUZZ_KIND picks the entry point (see entry.hpp), and for importers
// SWEEP_FUZZ_IMPORTER names the importer.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
#if defined(SWEEP_FUZZ_IMPORTER)
    static_cast<void>(sweep::fuzz::importer(SWEEP_FUZZ_IMPORTER, bytes));
#elif SWEEP_FUZZ_KIND_RESULTS
    static_cast<void>(sweep::fuzz::results(bytes));
#else
    static_cast<void>(sweep::fuzz::study(bytes));
#endif
    return 0;
}
