#include "apps/pipeline/synthesis_module.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <future>
#include <mutex>
#include <system_error>
#include <vector>

namespace aisketch {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  const SynthesisPlugin* plugin = nullptr;
  std::string why;
};

std::vector<fs::path> candidates() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("AISKETCH_TORCH_MODULE"); env && *env) return {fs::path(env)};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty()) {
    out.push_back(exe.parent_path() / kSynthesisPluginFile);
    out.push_back(exe.parent_path().parent_path() / "lib" / "aisketch" / kSynthesisPluginFile);
  }
  out.push_back(fs::path(AISKETCH_DEFAULT_TORCH_MODULE_DIR) / kSynthesisPluginFile);
  return out;
}

Loaded load() {
  Loaded r;
  std::string tried;
  for (const fs::path& p : candidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      tried += (tried.empty() ? "" : ", ") + p.string();
      continue;
    }
    // Never closed: the synthesizers it makes live until the process ends.
    void* handle = ::dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = ::dlerror();
      r.why = "the synthesis module " + p.string() + " cannot be loaded: " + (e ? e : "unknown error");
      return r;
    }
    using Entry = const SynthesisPlugin* (*)();
    const auto entry = reinterpret_cast<Entry>(::dlsym(handle, kSynthesisPluginEntry));
    const SynthesisPlugin* plugin = entry ? entry() : nullptr;
    if (!plugin || plugin->abi != kSynthesisPluginAbi) {
      r.why = "the synthesis module " + p.string() + " is from another build (no " + kSynthesisPluginEntry +
              " of ABI " + std::to_string(kSynthesisPluginAbi) + ")";
      return r;
    }
    r.plugin = plugin;
    return r;
  }
  r.why = std::string("the synthesis module ") + kSynthesisPluginFile + " was not found (looked for " + tried + ")";
  return r;
}

std::mutex g_mutex;
std::shared_future<Loaded> g_loading;

std::shared_future<Loaded> loading() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_loading.valid()) g_loading = std::async(std::launch::async, load).share();
  return g_loading;
}

}  // namespace

void preload_synthesis_module() { loading(); }

const SynthesisPlugin* synthesis_module(std::string* why) {
  const Loaded& r = loading().get();
  if (why) *why = r.why;
  return r.plugin;
}

}  // namespace aisketch
