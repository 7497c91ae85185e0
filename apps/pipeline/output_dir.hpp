// Writes a command's results all-or-nothing: files go to hidden temporary names in OUTDIR and are
// renamed into place together by commit(); anything not committed is removed.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace aisketch {

class OutputDir {
 public:
  // Creates the folder if needed; throws InputError when it cannot be created or written.
  explicit OutputDir(std::filesystem::path dir);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  void write(const std::string& name, const std::string& bytes);
  // The same for a file too large to hold in memory: `fill` streams it into the staged file.
  void write_with(const std::string& name, const std::function<void(std::ostream&)>& fill);
  // A file of an earlier run that this one does not produce (a stale drawing.gcode beside a report
  // that says none was written); removed at commit.
  void discard(const std::string& name);
  void commit();
  std::filesystem::path path_of(const std::string& name) const { return dir_ / name; }
  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path temp_of(const std::string& name) const;
  std::filesystem::path dir_;
  std::vector<std::string> staged_, discarded_;
  bool committed_ = false;
};

}  // namespace aisketch
