// The fast-loading copies of dlib's face models: the raw shape predictor reads back into the same
// model (the same landmarks to the bit on a face), a damaged or truncated cache file is refused and
// rebuilt, and the cached detector finds the same faces.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <dlib/opencv.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "tests/support/run_command.hpp"
#include "tests/support/synthetic_photos.hpp"
#include "tests/support/test_paths.hpp"
#include "vision/dlib_model_cache.hpp"
#include "vision/face_landmarks.hpp"

namespace aisketch {
namespace {

namespace fs = std::filesystem;

const std::string kModel = FaceDetectorOptions{}.shape_predictor_path;

std::vector<dlib::point> landmarks(const dlib::shape_predictor& sp, const cv::Mat& gray, const dlib::rectangle& box) {
  const dlib::full_object_detection d = sp(dlib::cv_image<unsigned char>(gray), box);
  std::vector<dlib::point> out;
  for (unsigned i = 0; i < d.num_parts(); ++i) out.push_back(d.part(i));
  return out;
}

class DlibModelCache : public ::testing::Test {
 protected:
  fs::path dir = testing::temp_dir("dlib-cache");
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(DlibModelCache, TheRawShapePredictorIsTheSameModel) {
  if (!fs::exists(kModel)) GTEST_SKIP() << kModel << " is missing (Debian package libdlib-data)";
  dlib::shape_predictor original;
  dlib::deserialize(kModel) >> original;
  const std::string raw = (dir / "sp.raw").string();
  fs::create_directories(dir);
  ASSERT_TRUE(write_raw_shape_predictor(original, raw));
  dlib::shape_predictor copy;
  ASSERT_TRUE(read_raw_shape_predictor(raw, copy));
  EXPECT_EQ(copy.num_parts(), original.num_parts());
  EXPECT_EQ(copy.num_features(), original.num_features());

  cv::Mat gray;
  cv::cvtColor(testing::synthetic_face().photo, gray, cv::COLOR_BGR2GRAY);
  // Boxes all over the face and beyond it: every tree's every leaf choice must agree.
  std::mt19937 rng(5);
  std::uniform_int_distribution<long> at(0, 200), side(60, 300);
  for (int k = 0; k < 40; ++k) {
    const long x = at(rng), y = at(rng), s = side(rng);
    const dlib::rectangle box(x, y, x + s, y + s);
    EXPECT_EQ(landmarks(copy, gray, box), landmarks(original, gray, box)) << "box " << x << "," << y << " side " << s;
  }

  // Truncated, or with one count damaged: refused, never a crash or a huge allocation.
  const std::string bytes = testing::slurp(raw);
  for (std::size_t cut : {std::size_t(0), std::size_t(7), std::size_t(100), bytes.size() / 2, bytes.size() - 1}) {
    std::ofstream(raw, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(cut));
    dlib::shape_predictor sp;
    EXPECT_FALSE(read_raw_shape_predictor(raw, sp)) << "cut at " << cut;
  }
  // The counts after the magic: the initial shape's (at 8), then the number of cascades (after its floats).
  const std::size_t forests_at = 16 + 4 * std::size_t(original.num_parts()) * 2;
  for (std::size_t offset : {std::size_t(8), forests_at}) {
    std::string damaged = bytes;
    for (std::size_t i = 0; i < 8; ++i) damaged[offset + i] = char(0xff);  // 2^64 - 1
    std::ofstream(raw, std::ios::binary | std::ios::trunc) << damaged;
    dlib::shape_predictor sp;
    EXPECT_FALSE(read_raw_shape_predictor(raw, sp)) << "count at " << offset;
  }
}

TEST_F(DlibModelCache, TheLoaderFillsTheCacheAndRebuildsADamagedOne) {
  if (!fs::exists(kModel)) GTEST_SKIP() << kModel << " is missing (Debian package libdlib-data)";
  const fs::path cache = dir / "cache";
  const dlib::shape_predictor first = load_shape_predictor(kModel, cache.string());
  std::vector<fs::path> raws;
  for (const auto& e : fs::directory_iterator(cache)) {
    if (e.path().extension() == ".raw") raws.push_back(e.path());
  }
  ASSERT_EQ(raws.size(), 1u) << "one raw copy, named for the model, its size and time, and dlib's version";
  fs::resize_file(raws[0], fs::file_size(raws[0]) / 3);
  const dlib::shape_predictor second = load_shape_predictor(kModel, cache.string());
  EXPECT_EQ(second.num_parts(), first.num_parts());
  dlib::shape_predictor reread;
  EXPECT_TRUE(read_raw_shape_predictor(raws[0].string(), reread)) << "the damaged copy was written again";

  EXPECT_THROW(load_shape_predictor((dir / "absent.dat").string(), cache.string()), std::exception);
}

TEST_F(DlibModelCache, TheCachedDetectorFindsTheSameFaces) {
  const fs::path cache = dir / "cache";
  dlib::frontal_face_detector fresh = load_face_detector("");
  dlib::frontal_face_detector filled = load_face_detector(cache.string());
  dlib::frontal_face_detector cached = load_face_detector(cache.string());
  std::ofstream(cache / "frontal_face_detector-dlib19.24.dat", std::ios::trunc) << "not a detector";
  dlib::frontal_face_detector rebuilt = load_face_detector(cache.string());
  cv::Mat gray;
  cv::cvtColor(testing::synthetic_face(1.0).photo, gray, cv::COLOR_BGR2GRAY);
  const auto expected = fresh(dlib::cv_image<unsigned char>(gray));
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(filled(dlib::cv_image<unsigned char>(gray)), expected);
  EXPECT_EQ(cached(dlib::cv_image<unsigned char>(gray)), expected);
  EXPECT_EQ(rebuilt(dlib::cv_image<unsigned char>(gray)), expected);
}

}  // namespace
}  // namespace aisketch
