// A model built outside sweep's tree, as a shared library the installed `sweep` loads at start
// (CONTRIBUTING.md, "A model of your own, out of tree"). The library exports one C entry point,
// sweep_model_plugin(), written by SWEEP_MODEL_PLUGIN(factory):
//
//   std::shared_ptr<const sweep::Model> make_my_model();
//   SWEEP_MODEL_PLUGIN(make_my_model)
//
// sweep reads api_version first (its place in the entry never moves) and refuses a plug-in built
// against another model API before it calls any of its C++ code: the Model class crosses the
// library boundary as a C++ object, so both sides must have been compiled from the same headers
// with the same standard library ABI.
#pragma once

#include <cstdint>
#include <memory>

#include "sweep/model.hpp"

namespace sweep {

// Bump with any change of the model API headers that changes what crosses the library boundary:
// a member or virtual function of Model, RunResult, RunContext, a declaration struct, InputView,
// the error classes. A plug-in built against another value is refused by name.
inline constexpr std::uint32_t model_api_version = 1;

// The standard library ABI the plug-in was compiled with (std::string, std::vector and
// std::shared_ptr cross the boundary): libstdc++'s old and new string ABIs do not mix.
#if defined(_GLIBCXX_USE_CXX11_ABI) && _GLIBCXX_USE_CXX11_ABI
inline constexpr const char* model_api_abi = "libstdc++ (C++11 ABI)";
#elif defined(__GLIBCXX__)
inline constexpr const char* model_api_abi = "libstdc++ (pre-C++11 ABI)";
#elif defined(_LIBCPP_VERSION)
inline constexpr const char* model_api_abi = "libc++";
#else
inline constexpr const char* model_api_abi = "unknown";
#endif

// What sweep_model_plugin() returns. Plain data; api_version stays the first member in every
// version of this header.
struct ModelPlugin {
    std::uint32_t api_version;
    const char* abi;                               // model_api_abi of the plug-in's build
    std::shared_ptr<const Model> (*make_model)();  // called once, after the checks
};

}  // namespace sweep

// The plug-in's entry point: `factory` is a function returning std::shared_ptr<const sweep::Model>.
#define SWEEP_MODEL_PLUGIN(factory)                                                                            \
    extern "C" __attribute__((visibility("default"))) const ::sweep::ModelPlugin* sweep_model_plugin() {       \
        static const ::sweep::ModelPlugin entry{::sweep::model_api_version, ::sweep::model_api_abi, &factory}; \
        return &entry;                                                                                         \
    }
