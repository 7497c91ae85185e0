#include "vision/dlib_model_cache.hpp"

#include <cstdint>
#include <cstdio>
#include <string_view>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <dlib/revision.h>

#include "core/input_error.hpp"

namespace aisketch {

namespace fs = std::filesystem;

namespace {

// shape_predictor keeps its model private and has no constructor that takes it whole; an explicit
// instantiation may name private members ([temp.spec.general]/6), which lets these accessors reach them.
template <typename Tag, typename Tag::type Member>
struct MemberAccess {
  friend typename Tag::type member_of(Tag) { return Member; }
};
struct InitialShape {
  using type = dlib::matrix<float, 0, 1> dlib::shape_predictor::*;
  friend type member_of(InitialShape);
};
struct Forests {
  using type = std::vector<std::vector<dlib::impl::regression_tree>> dlib::shape_predictor::*;
  friend type member_of(Forests);
};
struct AnchorIdx {
  using type = std::vector<std::vector<unsigned long>> dlib::shape_predictor::*;
  friend type member_of(AnchorIdx);
};
struct Deltas {
  using type = std::vector<std::vector<dlib::vector<float, 2>>> dlib::shape_predictor::*;
  friend type member_of(Deltas);
};
template struct MemberAccess<InitialShape, &dlib::shape_predictor::initial_shape>;
template struct MemberAccess<Forests, &dlib::shape_predictor::forests>;
template struct MemberAccess<AnchorIdx, &dlib::shape_predictor::anchor_idx>;
template struct MemberAccess<Deltas, &dlib::shape_predictor::deltas>;

constexpr char kMagic[8] = {'A', 'S', 'K', 'S', 'P', 'R', 'W', '1'};

struct Writer {
  std::ofstream out;
  void u64(std::uint64_t v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); }
  void floats(const float* p, std::size_t n) {
    u64(n);
    out.write(reinterpret_cast<const char*>(p), std::streamsize(n * sizeof(float)));
  }
};

// Reads from the file mapped into memory. Every count is checked against the bytes left (each counted
// thing takes at least 4), so a damaged file cannot make it allocate more than the file's size.
struct Reader {
  std::string_view bytes;
  std::size_t at = 0;
  bool ok = true;
  bool take(void* dst, std::size_t n) {
    if (!ok || bytes.size() - at < n) return ok = false;
    std::memcpy(dst, bytes.data() + at, n);
    at += n;
    return true;
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    if (!take(&v, sizeof v) || v > (bytes.size() - at) / 4) ok = false, v = 0;
    return v;
  }
  void floats(float* p, std::size_t n) { take(p, n * sizeof(float)); }
  void column(dlib::matrix<float, 0, 1>& m) {
    const std::uint64_t n = u64();
    m.set_size(long(n));
    if (n) floats(&m(0), n);
  }
};

std::string dlib_tag() {
  return "dlib" + std::to_string(DLIB_MAJOR_VERSION) + "." + std::to_string(DLIB_MINOR_VERSION);
}

// Writes through a uniquely named temporary and a rename, so a reader never sees half a file and two
// processes filling the cache at once do no harm.
template <typename WriteFn>
void write_atomically(const fs::path& file, WriteFn&& write) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) return;
  const fs::path tmp = file.string() + ".tmp-" + std::to_string(std::random_device{}());
  if (write(tmp.string())) fs::rename(tmp, file, ec);
  if (ec || fs::exists(tmp)) fs::remove(tmp, ec);
}

}  // namespace

bool write_raw_shape_predictor(const dlib::shape_predictor& sp, const std::string& file) {
  Writer w{std::ofstream(file, std::ios::binary)};
  if (!w.out) return false;
  w.out.write(kMagic, sizeof kMagic);
  const auto& initial = sp.*member_of(InitialShape{});
  w.floats(initial.size() ? &initial(0) : nullptr, std::size_t(initial.size()));
  const auto& forests = sp.*member_of(Forests{});
  w.u64(forests.size());
  for (const auto& forest : forests) {
    w.u64(forest.size());
    for (const auto& tree : forest) {
      w.u64(tree.splits.size());
      for (const auto& s : tree.splits) {
        w.u64(s.idx1), w.u64(s.idx2);
        w.out.write(reinterpret_cast<const char*>(&s.thresh), sizeof s.thresh);
      }
      w.u64(tree.leaf_values.size());
      for (const auto& leaf : tree.leaf_values) w.floats(leaf.size() ? &leaf(0) : nullptr, std::size_t(leaf.size()));
    }
  }
  const auto& anchors = sp.*member_of(AnchorIdx{});
  w.u64(anchors.size());
  for (const auto& a : anchors) {
    w.u64(a.size());
    for (unsigned long v : a) w.u64(v);
  }
  const auto& deltas = sp.*member_of(Deltas{});
  w.u64(deltas.size());
  for (const auto& d : deltas) {
    w.u64(d.size());
    for (const auto& v : d) {
      const float xy[2] = {v.x(), v.y()};
      w.out.write(reinterpret_cast<const char*>(xy), sizeof xy);
    }
  }
  w.out.write(kMagic, sizeof kMagic);  // a complete file ends as it starts
  return bool(w.out.flush());
}

bool read_raw_shape_predictor(const std::string& file, dlib::shape_predictor& sp) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  void* map = ::fstat(fd, &st) == 0 && st.st_size > 0
                  ? ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0)
                  : MAP_FAILED;
  ::close(fd);
  if (map == MAP_FAILED) return false;
  struct Unmap {
    void* p;
    std::size_t n;
    ~Unmap() { ::munmap(p, n); }
  } unmap{map, std::size_t(st.st_size)};
  Reader r;
  r.bytes = std::string_view(static_cast<const char*>(map), std::size_t(st.st_size));
  char magic[8] = {};
  if (!r.take(magic, sizeof magic) || !std::equal(magic, magic + 8, kMagic)) return false;
  dlib::shape_predictor out;
  r.column(out.*member_of(InitialShape{}));
  auto& forests = out.*member_of(Forests{});
  forests.resize(r.u64());
  for (auto& forest : forests) {
    forest.resize(r.u64());
    for (auto& tree : forest) {
      tree.splits.resize(r.u64());
      for (auto& s : tree.splits) {
        s.idx1 = r.u64(), s.idx2 = r.u64();
        r.floats(&s.thresh, 1);
      }
      tree.leaf_values.resize(r.u64());
      for (auto& leaf : tree.leaf_values) r.column(leaf);
      if (!r.ok) return false;
    }
  }
  auto& anchors = out.*member_of(AnchorIdx{});
  anchors.resize(r.u64());
  for (auto& a : anchors) {
    a.resize(r.u64());
    for (unsigned long& v : a) v = r.u64();
  }
  auto& deltas = out.*member_of(Deltas{});
  deltas.resize(r.u64());
  for (auto& d : deltas) {
    d.resize(r.u64());
    for (auto& v : d) {
      float xy[2] = {0, 0};
      r.floats(xy, 2);
      v = dlib::vector<float, 2>(xy[0], xy[1]);
    }
  }
  if (!r.take(magic, sizeof magic) || !std::equal(magic, magic + 8, kMagic) || r.at != r.bytes.size()) return false;
  if (forests.size() != anchors.size() || forests.size() != deltas.size() || out.num_parts() == 0) return false;
  sp = std::move(out);
  return true;
}

dlib::frontal_face_detector load_face_detector(const std::string& cache_dir) {
  const fs::path file =
      cache_dir.empty() ? fs::path() : fs::path(cache_dir) / ("frontal_face_detector-" + dlib_tag() + ".dat");
  if (!file.empty()) {
    std::ifstream in(file, std::ios::binary);
    if (in) {
      try {
        dlib::frontal_face_detector d;
        dlib::deserialize(d, in);
        if (d.num_detectors() > 0) return d;
      } catch (const std::exception&) {  // a damaged cache is rebuilt below
      }
    }
  }
  dlib::frontal_face_detector d = dlib::get_frontal_face_detector();
  if (!file.empty()) {
    write_atomically(file, [&](const std::string& tmp) {
      std::ofstream out(tmp, std::ios::binary);
      dlib::serialize(d, out);
      return bool(out.flush());
    });
  }
  return d;
}

dlib::shape_predictor load_shape_predictor(const std::string& path, const std::string& cache_dir) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  const auto mtime = fs::last_write_time(path, ec).time_since_epoch().count();
  fs::path file;
  if (!cache_dir.empty() && !ec) {
    std::ostringstream name;
    name << fs::path(path).stem().string() << "-" << size << "-" << mtime << "-" << dlib_tag() << ".raw";
    file = fs::path(cache_dir) / name.str();
  }
  dlib::shape_predictor sp;
  if (!file.empty() && read_raw_shape_predictor(file.string(), sp)) return sp;
  try {
    dlib::deserialize(path) >> sp;
  } catch (const std::exception& e) {
    throw InputError("the 68-landmark model '" + path + "' cannot be read: " + e.what());
  }
  if (!file.empty()) write_atomically(file, [&](const std::string& tmp) { return write_raw_shape_predictor(sp, tmp); });
  return sp;
}

}  // namespace aisketch
