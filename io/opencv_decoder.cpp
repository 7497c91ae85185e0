#include "io/opencv_decoder.hpp"

#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <type_traits>

#include <opencv2/imgcodecs.hpp>  // the declaration only: the library is opened below, never linked

namespace aisketch {

namespace {

using Imdecode = cv::Mat (*)(cv::InputArray, int);
static_assert(std::is_same_v<Imdecode, decltype(static_cast<cv::Mat (*)(cv::InputArray, int)>(&cv::imdecode))>);

// cv::imdecode(const cv::_InputArray&, int), as the OpenCV 4 library exports it.
constexpr const char* kImdecodeSymbol = "_ZN2cv8imdecodeERKNS_11_InputArrayEi";

struct Library {
  Imdecode imdecode = nullptr;
  std::string why;
};

const Library& library() {
  static Library lib;
  static std::once_flag once;
  std::call_once(once, [] {
    // Never closed: decoded pixels may be released by its allocator until the process ends.
    void* handle = ::dlopen(AISKETCH_IMGCODECS_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* e = ::dlerror();
      lib.why =
          std::string("cannot load ").append(AISKETCH_IMGCODECS_SONAME).append(": ").append(e ? e : "unknown error");
      return;
    }
    lib.imdecode = reinterpret_cast<Imdecode>(::dlsym(handle, kImdecodeSymbol));
    if (!lib.imdecode) lib.why = std::string(AISKETCH_IMGCODECS_SONAME).append(" has no cv::imdecode");
  });
  return lib;
}

}  // namespace

cv::Mat decode_with_opencv(const std::string& bytes) {
  const Library& lib = library();
  if (!lib.imdecode) throw std::runtime_error(lib.why);
  try {
    return lib.imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    return {};
  }
}

}  // namespace aisketch
