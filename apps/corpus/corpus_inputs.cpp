#include "apps/corpus/corpus_inputs.hpp"

#include <algorithm>
#include <regex>
#include <set>

#include "core/input_error.hpp"
#include "core/named_enum.hpp"

namespace aisketch {

namespace fs = std::filesystem;

const std::vector<std::string>& input_kind_names() {
  static const std::vector<std::string> names = {"sketch", "svg", "photo"};
  return names;
}

InputKind parse_input_kind(const std::string& from) {
  return parse_named<InputKind, InputError>(from, input_kind_names(), "--from");
}

namespace {

bool matches_kind(const fs::path& p, InputKind kind) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (kind == InputKind::Svg) return ext == ".svg";
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tif" || ext == ".tiff" ||
         ext == ".webp";
}

}  // namespace

std::vector<InputFile> collect_inputs(const std::vector<std::string>& paths, InputKind kind,
                                      const std::string& pattern) {
  std::regex re;
  try {
    re = std::regex(pattern.empty() ? ".*" : pattern);
  } catch (const std::regex_error& e) {
    throw InputError("--pattern '" + pattern + "' is not a valid regular expression: " + e.what());
  }
  std::vector<InputFile> out;
  std::set<std::string> ids;
  auto add = [&](const std::string& id, const fs::path& p) {
    std::string unique = id;
    for (int k = 2; ids.count(unique); ++k) unique = id + "#" + std::to_string(k);
    ids.insert(unique);
    out.push_back({unique, p});
  };
  for (const std::string& arg : paths) {
    const fs::path root(arg);
    std::error_code ec;
    if (fs::is_regular_file(root, ec)) {
      add(root.filename().string(), root);
      continue;
    }
    if (!fs::is_directory(root, ec)) throw InputError("'" + arg + "' is neither a file nor a folder");
    std::vector<InputFile> found;
    const std::string base = fs::weakly_canonical(root).filename().string();
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      const fs::path p = it->path();
      const std::string name = p.filename().string();
      if (!name.empty() && name[0] == '.') {
        if (it->is_directory()) it.disable_recursion_pending();
        continue;
      }
      if (!it->is_regular_file() || !matches_kind(p, kind) || !std::regex_search(name, re)) continue;
      found.push_back({base + "/" + fs::relative(p, root).generic_string(), p});
    }
    if (found.empty())
      throw InputError("'" + arg + "' holds no " + std::string(kind == InputKind::Svg ? "SVG" : "image") + " inputs" +
                       (pattern.empty() ? "" : " matching '" + pattern + "'"));
    std::sort(found.begin(), found.end(), [](const InputFile& a, const InputFile& b) { return a.id < b.id; });
    for (const auto& f : found) add(f.id, f.path);
  }
  return out;
}

std::string output_name_for(const std::string& id) {
  std::string s;
  for (char c : id) s += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.') ? c : '_';
  return s;
}

}  // namespace aisketch
