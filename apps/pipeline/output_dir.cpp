#include "apps/pipeline/output_dir.hpp"

#include <fstream>
#include <system_error>
#include <unistd.h>

#include "core/input_error.hpp"

namespace aisketch {

namespace fs = std::filesystem;

OutputDir::OutputDir(fs::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw InputError("output '" + dir_.string() + "' exists and is not a folder");
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw InputError("cannot create output folder '" + dir_.string() + "': " + ec.message());
  if (::access(dir_.c_str(), W_OK) != 0) throw InputError("output folder '" + dir_.string() + "' is not writable");
}

OutputDir::~OutputDir() {
  if (committed_) return;
  std::error_code ec;
  for (const auto& name : staged_) fs::remove(temp_of(name), ec);
}

fs::path OutputDir::temp_of(const std::string& name) const {
  return dir_ / ("." + name + ".tmp-" + std::to_string(::getpid()));
}

void OutputDir::write(const std::string& name, const std::string& bytes) {
  const fs::path tmp = temp_of(name);
  staged_.push_back(name);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("cannot write '" + tmp.string() + "'");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw InputError("cannot write '" + tmp.string() + "' (disk full?)");
}

void OutputDir::write_with(const std::string& name, const std::function<void(std::ostream&)>& fill) {
  const fs::path tmp = temp_of(name);
  staged_.push_back(name);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError("cannot write '" + tmp.string() + "'");
  fill(out);
  out.flush();
  if (!out) throw InputError("cannot write '" + tmp.string() + "' (disk full?)");
}

void OutputDir::discard(const std::string& name) { discarded_.push_back(name); }

void OutputDir::commit() {
  for (const auto& name : discarded_) {
    std::error_code ec;
    fs::remove(path_of(name), ec);
    if (ec) throw InputError("cannot remove the stale '" + path_of(name).string() + "': " + ec.message());
  }
  for (const auto& name : staged_) {
    std::error_code ec;
    fs::rename(temp_of(name), path_of(name), ec);
    if (ec) throw InputError("cannot move '" + temp_of(name).string() + "' into place: " + ec.message());
  }
  committed_ = true;
}

}  // namespace aisketch
