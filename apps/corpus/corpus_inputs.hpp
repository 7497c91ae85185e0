// The inputs of a bench or batch run: files named on the command line or found in folders, filtered by
// kind and an optional name pattern, each with an id unique across folders (folder name + relative path).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aisketch {

enum class InputKind { Sketch, Svg, Photo };
InputKind parse_input_kind(const std::string& from);  // "sketch", "svg", "photo"; InputError otherwise
const std::vector<std::string>& input_kind_names();   // in enum order

struct InputFile {
  std::string id;  // e.g. "aisketcher/with_preprocessing/a1_final.jpg"
  std::filesystem::path path;
};

// Folders are searched recursively; hidden files are skipped. Throws InputError for a missing path, a
// folder with no matching inputs, or a pattern that is not a valid regular expression.
std::vector<InputFile> collect_inputs(const std::vector<std::string>& paths, InputKind kind,
                                      const std::string& pattern = "");

// A file-system-safe folder name for an input id.
std::string output_name_for(const std::string& id);

}  // namespace aisketch
